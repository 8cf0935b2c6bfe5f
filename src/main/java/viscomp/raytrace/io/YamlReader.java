package viscomp.raytrace.io;

import java.io.IOException;
import java.io.Reader;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;

import viscomp.BadInputException;

/** Reads YAML with Jackson's streaming parser into {@link YamlNode}s that keep their line numbers. */
public final class YamlReader {
    private YamlReader() {}

    private static final YAMLFactory FACTORY = new YAMLFactory();

    public static YamlNode read(String file, Reader text) {
        JsonParser p = null;
        try {
            p = FACTORY.createParser(text);
            JsonToken first = p.nextToken();
            if (first == null) {
                throw new BadInputException(file, 1, "the file is empty; expected a scene (a map with camera, lights, shapes, ...)");
            }
            YamlNode root = readValue(file, p);
            if (p.nextToken() != null) {
                throw new BadInputException(file, line(p.currentTokenLocation()), "expected one YAML document, found more");
            }
            return root;
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            // Some problems (a document nested too deep) carry no location: the parser's own says where it stopped.
            if (at == null && p != null) at = p.currentLocation();
            String problem = e.getOriginalMessage().lines().findFirst().orElse("");
            throw new BadInputException(file, at == null ? 0 : line(at), "not valid YAML: " + problem, e);
        } catch (IOException e) {
            throw new BadInputException(file, 0, "cannot read: " + e.getMessage(), e);
        } finally {
            if (p != null) {
                try {
                    p.close();
                } catch (IOException e) {
                    // nothing was written; a reader that cannot close changes nothing
                }
            }
        }
    }

    private static int line(JsonLocation at) { return Math.max(1, at.getLineNr()); }

    private static YamlNode readValue(String file, JsonParser p) throws IOException {
        JsonToken t = p.currentToken();
        int line = line(p.currentTokenLocation());
        switch (t) {
            case START_OBJECT -> {
                YamlNode.YamlMap map = new YamlNode.YamlMap(file, line);
                while (p.nextToken() == JsonToken.FIELD_NAME) {
                    String key = p.currentName();
                    int keyLine = line(p.currentTokenLocation());
                    if (map.entries.containsKey(key)) {
                        throw new BadInputException(file, keyLine, "the key '" + key + "' appears twice in one map");
                    }
                    p.nextToken();
                    map.entries.put(key, readValue(file, p));
                    map.keyLines.put(key, keyLine);
                }
                return map;
            }
            case START_ARRAY -> {
                YamlNode.YamlList list = new YamlNode.YamlList(file, line);
                while (p.nextToken() != JsonToken.END_ARRAY) list.items.add(readValue(file, p));
                return list;
            }
            case VALUE_NULL -> {
                return new YamlNode.YamlScalar(file, line, "", true);
            }
            default -> {
                return new YamlNode.YamlScalar(file, line, p.getText(), false);
            }
        }
    }
}

package viscomp.cli;

import viscomp.BadInputException;

/** Parses {@code --size WxH}. */
final class Sizes {
    private Sizes() {}

    static int[] parse(String text) {
        String[] parts = text.toLowerCase(java.util.Locale.ROOT).split("x");
        if (parts.length == 2) {
            try {
                int w = Integer.parseInt(parts[0].trim());
                int h = Integer.parseInt(parts[1].trim());
                if (w > 0 && h > 0 && w <= 8192 && h <= 8192) return new int[] {w, h};
            } catch (NumberFormatException ignored) {
                // fall through to the message
            }
        }
        throw new BadInputException("--size '" + text + "': expected WIDTHxHEIGHT with each from 1 to 8192, e.g. 512x512");
    }
}

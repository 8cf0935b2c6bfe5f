package viscomp.sampling;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import viscomp.BadInputException;

class ImageTest {
    @TempDir
    Path dir;

    @Test
    void everyByteSurvivesDecodingAndEncodingInBothColourSpaces() {
        for (ColorSpace space : ColorSpace.values()) {
            for (int v = 0; v < 256; v++) assertEquals(v, space.encode(space.decode(v)), space + " byte " + v);
        }
        assertEquals(0.2159, ColorSpace.SRGB.decode(128), 1e-4, "sRGB 128 is about 22% of the light");
        assertEquals(128 / 255f, ColorSpace.LINEAR.decode(128), 0, "LINEAR leaves the value as it is");
        assertEquals(0, ColorSpace.SRGB.encode(Double.NaN), "NaN encodes to 0");
    }

    @Test
    void rowZeroIsTheTopOfTheFileAndWritingGivesBackTheSameBytes() throws IOException {
        BufferedImage file = new BufferedImage(3, 2, BufferedImage.TYPE_INT_ARGB);
        int[] argb = {0xff102030, 0x80405060, 0x00ffffff, 0xff000000, 0xfffefdfc, 0x7f7f7f7f};
        file.setRGB(0, 0, 3, 2, argb, 0, 3);
        Path png = dir.resolve("in.png"), out = dir.resolve("out.png");
        ImageIO.write(file, "png", png.toFile());
        Image image = Image.read(png, ColorSpace.SRGB);
        assertEquals(ColorSpace.SRGB.decode(0x10), image.get(0, 0, 0), 0, "pixel (0, 0) is the file's top-left");
        assertEquals(0x80 / 255f, image.get(1, 0, 3), 0, "alpha is never decoded");
        image.write(out, ColorSpace.SRGB);
        BufferedImage back = ImageIO.read(out.toFile());
        int[] seen = back.getRGB(0, 0, 3, 2, null, 0, 3);
        for (int i = 0; i < argb.length; i++) {
            if ((argb[i] >>> 24) == 0) continue; // fully transparent: the colour of nothing is not kept by every writer
            assertEquals(Integer.toHexString(argb[i]), Integer.toHexString(seen[i]), "pixel " + i);
        }
    }

    @Test
    void greyImagesAreReadFromTheirSamplesNotBrightenedByJavasGreyColourSpace() throws IOException {
        BufferedImage grey = new BufferedImage(2, 1, BufferedImage.TYPE_BYTE_GRAY);
        grey.getRaster().setSample(0, 0, 0, 8);
        grey.getRaster().setSample(1, 0, 0, 200);
        Path png = dir.resolve("grey.png");
        ImageIO.write(grey, "png", png.toFile());
        Image image = Image.read(png, ColorSpace.LINEAR);
        assertEquals(8 / 255f, image.get(0, 0, 0), 0, "grey 8 (getRGB would give 50)");
        assertEquals(200 / 255f, image.get(1, 0, 2), 0);
        assertEquals(1, image.get(1, 0, 3), 0);
    }

    @Test
    void aMissingFileOrOneThatIsNotAnImageIsBadInputNamingTheFile() throws IOException {
        Path missing = dir.resolve("nowhere.png");
        BadInputException e = assertThrows(BadInputException.class, () -> Image.read(missing, ColorSpace.SRGB));
        assertTrue(e.getMessage().contains("nowhere.png"), e.getMessage());
        Path text = Files.writeString(dir.resolve("notes.png"), "not a picture");
        e = assertThrows(BadInputException.class, () -> Image.read(text, ColorSpace.SRGB));
        assertTrue(e.getMessage().contains("notes.png"), e.getMessage());
    }

    @Test
    void quantizedHoldsWhatAnEightBitFileWouldHold() {
        Image image = new Image(1, 1);
        image.setRgba(0, 0, 0.3f, 0.0001f, 1.7f, 0.5f);
        Image q = image.quantized(ColorSpace.SRGB);
        assertArrayEquals(new float[] {ColorSpace.SRGB.decode(ColorSpace.SRGB.encode(0.3)), ColorSpace.SRGB.decode(0), 1, 128 / 255f},
                new float[] {q.get(0, 0, 0), q.get(0, 0, 1), q.get(0, 0, 2), q.get(0, 0, 3)}, 0);
        assertFalse(q == image);
        assertThrows(IndexOutOfBoundsException.class, () -> image.get(1, 0, 0));
        assertThrows(IndexOutOfBoundsException.class, () -> image.get(0, 0, 4));
    }
}

package viscomp.raytrace.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import java.util.Random;

import org.junit.jupiter.api.Test;

/** The mesh readers' fast path must read every number exactly as Double.parseDouble does, and hand back what it cannot. */
class LineScannerTest {
    private static double first(String line) { return new LineScanner().reset(line).number(); }

    @Test
    void decimalsAreReadBitForBitAsParseDoubleReadsThem() {
        Random random = new Random(167);
        for (int i = 0; i < 200_000; i++) {
            String token = switch (i % 4) {
                case 0 -> Double.toString(random.nextGaussian() * Math.pow(10, random.nextInt(12) - 6));
                case 1 -> String.format(Locale.ROOT, "%." + random.nextInt(16) + "f", random.nextDouble() * 2 - 1);
                case 2 -> String.format(Locale.ROOT, "%." + random.nextInt(14) + "e", (random.nextDouble() - 0.5) * 1e6);
                default -> Float.toString((float) (random.nextGaussian() * 3));
            };
            double expected = Double.parseDouble(token);
            assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(first(token + " 1")), token);
        }
        for (String token : new String[] {"-0", "-0.0", "+5", ".5", "5.", "007", "1e22", "1e-22", "123456789012345e-22",
                "0.30000000000000004", "1.7976931348623157e308", "4.9e-324", "0x1p3", "1d", "2.5f", "1234567890123456789"}) {
            assertEquals(Double.doubleToRawLongBits(Double.parseDouble(token)), Double.doubleToRawLongBits(first(token)), token);
        }
    }

    @Test
    void whatIsNotAFiniteNumberIsNaNAndAnIndexWithASlashIsNoInteger() {
        for (String token : new String[] {"", "x", ".", "-", "1e", "1e+", "nan", "NaN", "inf", "-Infinity", "1e999", "1.5#c", "1,5"}) {
            assertTrue(Double.isNaN(first(token)), "'" + token + "'");
        }
        LineScanner scan = new LineScanner().reset("f 1 -2 3/4 5");
        assertTrue(scan.keyword('f'));
        assertEquals(1, scan.integer());
        assertEquals(-2, scan.integer());
        assertEquals(Integer.MIN_VALUE, scan.integer(), "3/4 is left to the general reader");
        assertTrue(!new LineScanner().reset("vt 1 2").keyword('v'), "vt is not v");
    }
}

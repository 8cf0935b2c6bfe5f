package viscomp.raytrace.io;

/**
 * Reads the common lines of mesh files in place (a keyword, then plain numbers), without splitting them into token
 * strings: in a fresh JVM that splitting was most of the time of reading a mesh. Anything out of the ordinary gives
 * NaN or {@link Integer#MIN_VALUE}, and the reader then reads the line the general way, which names any problem.
 */
final class LineScanner {
    /** 10^0 .. 10^22: the powers of ten a double holds exactly. */
    private static final double[] POWERS = new double[23];

    static {
        POWERS[0] = 1;
        for (int i = 1; i < POWERS.length; i++) POWERS[i] = POWERS[i - 1] * 10;
    }

    private String line;
    private int pos;

    LineScanner reset(String text) {
        line = text;
        pos = 0;
        skipSpace();
        return this;
    }

    /** Whether the line starts with the one-letter keyword {@code k} followed by a space or tab (then skipped). */
    boolean keyword(char k) {
        if (pos + 1 < line.length() && line.charAt(pos) == k && isSpace(line.charAt(pos + 1))) {
            pos += 2;
            skipSpace();
            return true;
        }
        return false;
    }

    /** Whether only spaces and tabs are left (a comment, among others, is not the end: the general reader takes it). */
    boolean atEnd() {
        return pos == line.length();
    }

    /**
     * The next number, exactly as {@link Double#parseDouble} reads it, when it is a plain decimal ({@code -12.5e-3}) of
     * at most 15 digits with a power of ten up to 22 either way: then digits and power are exact doubles and one
     * multiplication or division rounds once, correctly (Clinger's fast path). Else the number is handed to
     * parseDouble; NaN when it is no finite number.
     */
    double number() {
        int start = pos, n = line.length();
        boolean negative = false;
        if (pos < n && (line.charAt(pos) == '-' || line.charAt(pos) == '+')) negative = line.charAt(pos++) == '-';
        long digits = 0;
        int count = 0, scale = 0;
        boolean any = false;
        while (pos < n && isDigit(line.charAt(pos))) {
            any = true;
            if (digits != 0 || line.charAt(pos) != '0') count++;
            digits = digits * 10 + (line.charAt(pos++) - '0');
            if (count > 15) return slow(start);
        }
        if (pos < n && line.charAt(pos) == '.') {
            pos++;
            while (pos < n && isDigit(line.charAt(pos))) {
                any = true;
                if (digits != 0 || line.charAt(pos) != '0') count++;
                digits = digits * 10 + (line.charAt(pos++) - '0');
                scale--;
                if (count > 15) return slow(start);
            }
        }
        if (!any) return slow(start);
        if (pos < n && (line.charAt(pos) == 'e' || line.charAt(pos) == 'E')) {
            pos++;
            boolean negativeExponent = false;
            if (pos < n && (line.charAt(pos) == '-' || line.charAt(pos) == '+')) negativeExponent = line.charAt(pos++) == '-';
            int exponent = 0, exponentDigits = 0;
            while (pos < n && isDigit(line.charAt(pos))) {
                exponent = exponent * 10 + (line.charAt(pos++) - '0');
                if (++exponentDigits > 3) return slow(start);
            }
            if (exponentDigits == 0) return slow(start);
            scale += negativeExponent ? -exponent : exponent;
        }
        if (pos < n && !isSpace(line.charAt(pos))) return slow(start);
        if (scale < -22 || scale > 22) return slow(start);
        double value = scale >= 0 ? digits * POWERS[scale] : digits / POWERS[-scale];
        skipSpace();
        return negative ? -value : value;
    }

    /** The next whole number without sign or with '-', or {@link Integer#MIN_VALUE} for anything else (a '/', say). */
    int integer() {
        int n = line.length();
        boolean negative = pos < n && line.charAt(pos) == '-';
        if (negative) pos++;
        long value = 0;
        int digits = 0;
        while (pos < n && isDigit(line.charAt(pos))) {
            value = value * 10 + (line.charAt(pos++) - '0');
            if (++digits > 9) return Integer.MIN_VALUE;
        }
        if (digits == 0 || pos < n && !isSpace(line.charAt(pos))) return Integer.MIN_VALUE;
        skipSpace();
        return (int) (negative ? -value : value);
    }

    /** A number that is not a plain short decimal: parseDouble's reading of its token, NaN when it is no finite number. */
    private double slow(int start) {
        int end = start;
        while (end < line.length() && !isSpace(line.charAt(end))) end++;
        pos = end;
        skipSpace();
        try {
            double v = Double.parseDouble(line.substring(start, end));
            return Double.isFinite(v) ? v : Double.NaN;
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }

    private void skipSpace() {
        while (pos < line.length() && isSpace(line.charAt(pos))) pos++;
    }

    private static boolean isSpace(char c) { return c == ' ' || c == '\t'; }

    private static boolean isDigit(char c) { return c >= '0' && c <= '9'; }
}

package viscomp.gl;

/** A rectangle of pixels, {@code x} from the left and {@code y} from the top of its frame (as images count). */
public record Rect(int x, int y, int width, int height) {

    /** Whether the pixel (px, py) lies inside. */
    public boolean contains(int px, int py) {
        return px >= x && px < x + width && py >= y && py < y + height;
    }

    public int right() {
        return x + width;
    }

    public int bottom() {
        return y + height;
    }
}

package viscomp.gl;

/**
 * The time of one animation in a demo (the camera sliding, a light circling) that a key can stop and start:
 * stopped, it stands where it is, and started again it goes on from there instead of jumping.
 * It follows the frames' clock ({@link Frame#timeSeconds()}), which is always 0 in snapshots, so there it is 0 too.
 */
public final class PausableClock {
    private double shown;
    private double lastFrameTime;
    private boolean running = true;

    /** The animation's time at a frame drawn at {@code frameTime}: the frame clock's progress while running. */
    public double at(double frameTime) {
        if (running) shown += Math.max(0, frameTime - lastFrameTime); // a clock that starts again (a new demo) does not go back
        lastFrameTime = frameTime;
        return shown;
    }

    public void toggle() {
        running = !running;
    }

    public boolean running() {
        return running;
    }
}

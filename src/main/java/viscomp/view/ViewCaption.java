package viscomp.view;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import viscomp.Stubs;
import viscomp.raytrace.accel.RayCounters;
import viscomp.raytrace.render.ProgressiveRender;
import viscomp.raytrace.render.RenderStats;

/**
 * The lines {@code view} writes over its picture: the switches, how far the picture is refined, and the last
 * complete picture's exact counts (rays per kind, tests per ray, its time), so that an audience reads what each key
 * did to the work as well as to the picture.
 */
public final class ViewCaption {
    private ViewCaption() {}

    /** The keys, as H shows them and {@code view --help} lists them. */
    public static final List<String> KEYS = List.of(
            "0-9  maximum depth (0: ray casting)",
            "S  shadow rays on/off",
            "R  reflection rays on/off",
            "T  refraction rays on/off",
            "A  antialiasing: the scene's, 1, 4, 16 jittered, 16 adaptive",
            "B  accelerator: bvh, kdtree, none",
            "drag  orbit the camera about its look-at point",
            "wheel, + and -  zoom; arrows  orbit by 10 degrees",
            "Home  the scene's own camera",
            "C  caption on/off",
            "P  write a PNG of what the window shows",
            "H  these keys",
            "Esc  quit");

    /**
     * The caption: the scene and the switches; the sampling, the accelerator, the size and how far the picture is; then
     * the last complete picture's rays per kind, tests per ray and time. Parts of a line are separated by
     * {@link ViewPainter#SEPARATOR}, where a narrow window breaks it.
     */
    public static List<String> lines(ViewSession session) {
        String gap = ViewPainter.SEPARATOR;
        List<String> lines = new ArrayList<>();
        lines.add(String.join(gap, session.title(), "depth " + session.maxDepth(), "shadows " + onOff(session.shadows()),
                "reflection " + onOff(session.reflection()), "refraction " + onOff(session.refraction())));
        var settings = session.currentScene().settings();
        Orbit orbit = session.orbitState();
        List<String> second = new ArrayList<>(List.of(session.sampling().label(), session.accelerator().id(),
                settings.width() + " x " + settings.height(), progress(session, session.render())));
        if (!orbit.isHome()) {
            second.add(String.format(Locale.ROOT, "camera turned %.0f deg, distance x %.2f", orbit.azimuthDegrees(), orbit.zoomFactor()));
        }
        lines.add(String.join(gap, second));
        RenderStats last = session.lastFullFrame();
        if (last == null) {
            lines.add("rays: counted when the first picture is complete");
        } else {
            RayCounters.Rays rays = last.counts().rays;
            double total = Math.max(1, rays.total());
            lines.add(
                    String.format(Locale.ROOT, "rays:   %,d primary" + gap + "%,d shadow" + gap + "%,d reflection" + gap + "%,d refraction",
                            rays.primary, rays.shadow, rays.reflection, rays.refraction));
            lines.add(String.format(Locale.ROOT, "tests a ray: %.1f primitive, %.1f box" + gap + "last full frame %.2f s (%s, %d threads)",
                    last.counts().tests.primitive / total, last.counts().tests.box / total, last.renderMillis() / 1000, last.accelerator(),
                    last.threads()));
        }
        return lines;
    }

    private static String progress(ViewSession session, ProgressiveRender r) {
        Throwable failed = session.failure();
        if (failed != null) {
            return "stopped: " + Stubs.stubMessage(failed).map(m -> "not done yet: " + m).orElse(String.valueOf(failed.getMessage()));
        }
        if (session.isBuilding() || r == null) return "building the " + session.accelerator().id() + " ...";
        if (r.isComplete()) return String.format(Locale.ROOT, "complete in %.2f s", r.millis() / 1000);
        int done = r.stagesDone();
        List<ProgressiveRender.Stage> stages = r.stages();
        return "refining " + (done + 1) + "/" + stages.size() + ": " + stages.get(Math.min(done, stages.size() - 1)).name();
    }

    private static String onOff(boolean on) { return on ? "on" : "OFF"; }
}

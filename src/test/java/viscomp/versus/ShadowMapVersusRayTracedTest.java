package viscomp.versus;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

import viscomp.gl.GlExtension;
import viscomp.gl.GlThread;
import viscomp.raytrace.math.Vec3;
import viscomp.testing.Cli;
import viscomp.testing.Images;
import viscomp.texture.ShadowMapLab;
import viscomp.texture.ShadowMapScene;
import viscomp.versus.ExactShadowRays.Truth;

/**
 * The shadow map against the ray tracer: the marks lie where the shadow map is known to be wrong (acne at bias 0,
 * peter panning at the thin wall's foot at bias 0.5) and nowhere in the middle of a lit or shadowed patch at the lab's
 * default; where the tests agree the two halves are shaded alike.
 */
@ExtendWith(GlExtension.class)
class ShadowMapVersusRayTracedTest {
    static final int W = 320, H = 240;

    @TempDir
    Path dir;

    private static ShadowMapVersusRayTraced.Result versus(GlThread gl, ShadowMapLab.Mode mode) {
        ShadowMapLab lab = new ShadowMapLab();
        lab.selectMode(mode);
        return ShadowMapVersusRayTraced.render(gl, lab, W, H, Duration.ofMinutes(2));
    }

    /** Whether every pixel within {@code radius} shows the same object in the same state (lit or not) as (x, y). */
    private static boolean interior(ExactShadowRays.Picture p, int x, int y, int radius) {
        for (int dy = -radius; dy <= radius; dy++) {
            for (int dx = -radius; dx <= radius; dx++) {
                int xx = x + dx, yy = y + dy;
                if (xx < 0 || yy < 0 || xx >= W || yy >= H) return false;
                if (p.truth(xx, yy) != p.truth(x, y) || p.kind()[yy * W + xx] != p.kind()[y * W + x]) return false;
            }
        }
        return true;
    }

    /**
     * The cosine between the surface's normal and the way to the light. Where it is small a fixed bias is too small
     * (the map's texel spans a long way in depth there) and the map is wrong near the terminator: rightly marked, but
     * not what this test checks.
     */
    private static double facing(ExactShadowRays.Picture p, int x, int y) {
        int i = y * W + x;
        return p.normal()[i].dot(ShadowMapScene.standard().light().position().minus(p.point()[i]).normalized());
    }

    @Test
    void atTheLabsDefaultNothingIsMarkedAwayFromTheShadowsEdgesAndTheHalvesAgree(GlThread gl) {
        ShadowMapVersusRayTraced.Result r = versus(gl, ShadowMapLab.Mode.SHADOWED);
        int interior = 0, markedInterior = 0, agreeing = 0, shadedAlike = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                Truth t = r.exact().truth(x, y);
                if ((t == Truth.LIT || t == Truth.SHADOWED) && interior(r.exact(), x, y, 2) && facing(r.exact(), x, y) > 0.3) {
                    interior++;
                    if (r.mark(x, y) != 0) markedInterior++;
                }
                if (r.mark(x, y) == 0) {
                    agreeing++;
                    int a = r.shadowMap().getRGB(x, y), b = r.rayTraced().getRGB(x, y);
                    int d = Math.max(Math.abs(Images.r(a) - Images.r(b)),
                            Math.max(Math.abs(Images.g(a) - Images.g(b)), Math.abs(Images.b(a) - Images.b(b))));
                    if (d <= 6) shadedAlike++;
                }
            }
        }
        assertTrue(interior > W * H / 3, "most of the picture is away from an edge: " + interior);
        assertEquals(0, markedInterior,
                "marks in the middle of a lit or a shadowed patch facing the light, where 2048 with bias 0.02 is right");
        assertTrue(r.falseShadows() + r.missedShadows() < 0.01 * r.compared(),
                "at most 1% disagree: " + r.falseShadows() + " + " + r.missedShadows());
        assertTrue(shadedAlike > 0.99 * agreeing,
                "where the shadow tests agree the halves are shaded alike: " + shadedAlike + " of " + agreeing);
        assertEquals(2 * W, r.image().getWidth(), "side by side");
    }

    @Test
    void atBiasZeroTheLitFloorIsMarkedRedForAcne(GlThread gl) {
        ShadowMapVersusRayTraced.Result r = versus(gl, ShadowMapLab.Mode.NO_BIAS);
        int litFloor = 0, red = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                if (r.mark(x, y) == ShadowMapVersusRayTraced.FALSE_SHADOW) {
                    assertEquals(Truth.LIT, r.exact().truth(x, y), "red only where lit");
                    assertEquals(ShadowMapVersusRayTraced.FALSE_SHADOW, r.shadowMap().getRGB(x, y) & 0xffffff, "the mark is drawn");
                }
                if (r.exact().truth(x, y) == Truth.LIT && r.exact().kind()[y * W + x] == ShadowMapScene.Kind.FLOOR) {
                    litFloor++;
                    if (r.mark(x, y) == ShadowMapVersusRayTraced.FALSE_SHADOW) red++;
                }
            }
        }
        assertTrue(red > 0.2 * litFloor, "acne: red over a fifth of the lit floor: " + red + " of " + litFloor);
    }

    @Test
    void atBiasHalfTheThinWallsShadowComesLooseAndItsFootIsMarkedYellow(GlThread gl) {
        ShadowMapVersusRayTraced.Result r = versus(gl, ShadowMapLab.Mode.LARGE_BIAS);
        ShadowMapScene.Box wall = ShadowMapScene.standard().boxes().get(1);
        int yellow = 0, nearTheFoot = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                if (r.mark(x, y) != ShadowMapVersusRayTraced.MISSED_SHADOW) continue;
                assertEquals(Truth.SHADOWED, r.exact().truth(x, y), "yellow only where shadowed");
                yellow++;
                Vec3 p = r.exact().point()[y * W + x];
                if (p.y() < 0.05 && p.x() > wall.min().x() - 0.6 && p.x() < wall.max().x() + 0.6 && p.z() > wall.min().z() - 0.1
                        && p.z() < wall.max().z() + 0.1) {
                    nearTheFoot++;
                }
            }
        }
        assertTrue(nearTheFoot > 30, "the floor by the wall's foot, in its shadow, shown lit: " + nearTheFoot);
        assertTrue(nearTheFoot > yellow / 2, "most yellow is at the wall's foot: " + nearTheFoot + " of " + yellow);
        assertTrue(r.falseShadows() < yellow / 3, "a large bias errs towards light, not shadow: " + r.falseShadows() + " red");
    }

    @Test
    void snapshotWritesTheTwoHalvesAndRefusesALabWithoutARayTracedCounterpart() throws Exception {
        Path png = dir.resolve("versus.png");
        Cli.Result r = Cli.run("snapshot", "shadow-map", "--mode", "no-bias", "--versus-ray-traced", "--size", "160x120", "--out",
                png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(320, image.getWidth(), "two 160-pixel halves");
        assertEquals(120, image.getHeight());
        assertTrue(r.out().contains("shadowed that the light reaches (red)"), r.out());
        int red = 0;
        for (int y = 0; y < 120; y++)
            for (int x = 0; x < 160; x++) if ((image.getRGB(x, y) & 0xffffff) == ShadowMapVersusRayTraced.FALSE_SHADOW) red++;
        assertTrue(red > 1000, "bias 0's acne is marked in the written image: " + red);

        Path other = dir.resolve("other.png");
        Cli.Result bad = Cli.run("snapshot", "textured-quad", "--versus-ray-traced", "--out", other.toString());
        assertEquals(2, bad.code(), bad.err());
        assertTrue(bad.err().contains("only the shadow-map lab"), bad.err());
        assertFalse(Files.exists(other), "no image");
    }
}

package viscomp.sampling;

import java.util.ArrayList;
import java.util.List;

/**
 * Texture lookups to ask both GL and the CPU sampler about, in float32 as the shader sees them. Probes
 * are laid out in square blocks of pixels whose probes share λ and the derivatives; their coordinates
 * differ. llvmpipe takes the level of detail once per 2x2 quad, and a SIMD vector of its fragment shader
 * spans more than one quad: blocks of 4x4 keep every vector on one λ, as a smoothly varying λ in a real
 * frame does; blocks of 2x2 let quads of one vector differ (see the edge-tie test).
 */
final class ProbeSet {
    static final int GRID_WIDTH = 64;

    private final int block;
    final List<float[]> probes = new ArrayList<>(); // s, t, lod, dsdx, dtdx, dsdy, dtdy

    /** Probes in blocks of {@code block x block} pixels (2 or 4). */
    ProbeSet(int block) {
        this.block = block;
    }

    ProbeSet() {
        this(4);
    }

    int perBlock() {
        return block * block;
    }

    /** Adds one block: up to block^2 coordinates (s0, t0, s1, t1, ...) sharing λ and derivatives. */
    void addBlock(float[] coords, float lod, float dsdx, float dtdx, float dsdy, float dtdy) {
        for (int i = 0; i < perBlock(); i++) {
            int k = Math.min(i, coords.length / 2 - 1) * 2;
            probes.add(new float[] {coords[k], coords[k + 1], lod, dsdx, dtdx, dsdy, dtdy});
        }
    }

    /** Adds coordinates a block at a time, each block with the next λ from {@code lods} (cycling). */
    void addWithLods(List<float[]> coords, float[] lods) {
        int n = perBlock();
        for (int b = 0; b * n < coords.size(); b++) {
            float[] st = new float[2 * n];
            for (int i = 0; i < n; i++) {
                float[] c = coords.get(Math.min(coords.size() - 1, b * n + i));
                st[2 * i] = c[0];
                st[2 * i + 1] = c[1];
            }
            addBlock(st, lods[b % lods.length], 0, 0, 0, 0);
        }
    }

    int size() {
        return probes.size();
    }

    /** A multiple of 4, so that blocks stay aligned whichever way up the driver stores the rows. */
    int gridHeight() {
        int blocks = (probes.size() + perBlock() - 1) / perBlock();
        int blocksPerRow = GRID_WIDTH / block;
        int rows = block * ((blocks + blocksPerRow - 1) / blocksPerRow);
        return (rows + 3) / 4 * 4;
    }

    /** The grid pixel index (x + y * width) of probe p. */
    int pixelOf(int p) {
        int b = p / perBlock(), in = p % perBlock(), blocksPerRow = GRID_WIDTH / block;
        int x = block * (b % blocksPerRow) + in % block;
        int y = block * (b / blocksPerRow) + in / block;
        return y * GRID_WIDTH + x;
    }

    /** The two RGBA32F inputs of {@link GlProbe#run}: s, t, lod, 0 and the four derivatives. */
    float[][] gridInputs() {
        int pixels = GRID_WIDTH * gridHeight();
        float[] a = new float[pixels * 4], d = new float[pixels * 4];
        for (int p = 0; p < probes.size(); p++) {
            float[] pr = probes.get(p);
            int i = pixelOf(p) * 4;
            a[i] = pr[0];
            a[i + 1] = pr[1];
            a[i + 2] = pr[2];
            d[i] = pr[3];
            d[i + 1] = pr[4];
            d[i + 2] = pr[5];
            d[i + 3] = pr[6];
        }
        return new float[][] {a, d};
    }

    float s(int p) { return probes.get(p)[0]; }

    float t(int p) { return probes.get(p)[1]; }

    float lod(int p) { return probes.get(p)[2]; }

    float dsdx(int p) { return probes.get(p)[3]; }

    float dtdx(int p) { return probes.get(p)[4]; }

    float dsdy(int p) { return probes.get(p)[5]; }

    float dtdy(int p) { return probes.get(p)[6]; }
}

package viscomp.gl;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;

/**
 * An offscreen framebuffer object (RGBA8 colour, 24-bit depth) that snapshots draw into, read back
 * as an image whose first row is the top of the screen (GL's first row is the bottom).
 */
public final class RenderTarget {
    private final int width;
    private final int height;
    private final int framebuffer;
    private final int colour;
    private final int depth;

    private RenderTarget(int width, int height, int framebuffer, int colour, int depth) {
        this.width = width;
        this.height = height;
        this.framebuffer = framebuffer;
        this.colour = colour;
        this.depth = depth;
    }

    public static RenderTarget create(GL3 gl, int width, int height) {
        int[] ids = new int[3];
        gl.glGenFramebuffers(1, ids, 0);
        gl.glGenRenderbuffers(2, ids, 1);
        gl.glBindRenderbuffer(GL.GL_RENDERBUFFER, ids[1]);
        gl.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, width, height);
        gl.glBindRenderbuffer(GL.GL_RENDERBUFFER, ids[2]);
        gl.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, width, height);
        gl.glBindRenderbuffer(GL.GL_RENDERBUFFER, 0);
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, ids[0]);
        gl.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, ids[1]);
        gl.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, ids[2]);
        int status = gl.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER);
        if (status != GL.GL_FRAMEBUFFER_COMPLETE) {
            throw new IllegalStateException("offscreen framebuffer incomplete: 0x" + Integer.toHexString(status));
        }
        GlCheck.check(gl, "creating a " + width + "x" + height + " render target");
        return new RenderTarget(width, height, ids[0], ids[1], ids[2]);
    }

    public int framebuffer() {
        return framebuffer;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Reads the colour attachment into an sRGB image, top row first. */
    public BufferedImage read(GL3 gl) {
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer);
        return readPixels(gl, width, height);
    }

    /** Reads the currently bound read framebuffer (RGBA8), flipping rows so the image is top row first. */
    public static BufferedImage readPixels(GL3 gl, int width, int height) {
        ByteBuffer pixels = Buffers.newDirectByteBuffer(width * height * 4);
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1);
        gl.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, pixels);
        GlCheck.check(gl, "glReadPixels");
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        int[] row = new int[width];
        for (int y = 0; y < height; y++) {
            int base = (height - 1 - y) * width * 4; // GL row 0 is the bottom of the screen
            for (int x = 0; x < width; x++) {
                int i = base + x * 4;
                row[x] = (pixels.get(i) & 0xff) << 16 | (pixels.get(i + 1) & 0xff) << 8 | (pixels.get(i + 2) & 0xff);
            }
            image.setRGB(0, y, width, 1, row, 0, width);
        }
        return image;
    }

    public void delete(GL3 gl) {
        gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0);
        gl.glDeleteFramebuffers(1, new int[] {framebuffer}, 0);
        gl.glDeleteRenderbuffers(2, new int[] {colour, depth}, 0);
    }
}

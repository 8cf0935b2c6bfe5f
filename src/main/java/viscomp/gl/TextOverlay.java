package viscomp.gl;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.nio.ByteBuffer;
import java.util.HashMap;
import java.util.Map;

/**
 * Puts {@link TextBlock}s over a frame: each box's picture is uploaded as a texture (again only when its text
 * changes) and drawn pixel for pixel into its rectangle, blended over what is there. One per GL context; the
 * frame's framebuffer must be bound. Slots name the boxes (the caption of each side, the help), so each keeps
 * its texture.
 */
public final class TextOverlay {
    private int program;
    private final int[] vertexArray = new int[1];
    private final Map<String, Slot> slots = new HashMap<>();

    private static final class Slot {
        final int[] texture = new int[1];
        TextBlock block;
    }

    public void init(GL3 gl) {
        program = Shaders.loadProgram(gl, "harness", "overlay");
        gl.glUseProgram(program);
        gl.glUniform1i(gl.glGetUniformLocation(program, "box"), 0);
        gl.glUseProgram(0);
        gl.glGenVertexArrays(1, vertexArray, 0); // the corners come from gl_VertexID, but a core profile needs a VAO
    }

    /**
     * Draws {@code block} with its top-left corner {@code x} pixels from the left and {@code y} from the top of a
     * frame {@code frameHeight} pixels high; returns where it went.
     */
    public Rect draw(GL3 gl, String slot, TextBlock block, int frameHeight, int x, int y) {
        Slot s = slots.computeIfAbsent(slot, k -> new Slot());
        if (s.texture[0] == 0) gl.glGenTextures(1, s.texture, 0);
        gl.glActiveTexture(GL.GL_TEXTURE0);
        gl.glBindTexture(GL.GL_TEXTURE_2D, s.texture[0]);
        if (!block.equals(s.block)) {
            upload(gl, block.image());
            s.block = block;
        }
        Rect box = new Rect(x, y, block.width(), block.height());
        gl.glViewport(box.x(), frameHeight - box.bottom(), box.width(), box.height());
        gl.glEnable(GL.GL_BLEND);
        gl.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA); // the box is premultiplied
        gl.glDisable(GL.GL_DEPTH_TEST);
        gl.glUseProgram(program);
        gl.glBindVertexArray(vertexArray[0]);
        gl.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, 4);
        gl.glBindVertexArray(0);
        gl.glUseProgram(0);
        gl.glDisable(GL.GL_BLEND);
        gl.glBindTexture(GL.GL_TEXTURE_2D, 0);
        return box;
    }

    /** The box's picture, top row first, as the texture's rows 0, 1, ... (the shader turns it upright). */
    private static void upload(GL3 gl, BufferedImage image) {
        int w = image.getWidth(), h = image.getHeight();
        int[] argbPremultiplied = ((DataBufferInt) image.getRaster().getDataBuffer()).getData(); // TYPE_INT_ARGB_PRE
        ByteBuffer texels = Buffers.newDirectByteBuffer(w * h * 4);
        for (int p : argbPremultiplied) texels.put((byte) (p >> 16)).put((byte) (p >> 8)).put((byte) p).put((byte) (p >>> 24));
        texels.flip();
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        gl.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
    }

    public void dispose(GL3 gl) {
        for (Slot s : slots.values()) gl.glDeleteTextures(1, s.texture, 0);
        slots.clear();
        gl.glDeleteVertexArrays(1, vertexArray, 0);
        gl.glDeleteProgram(program);
        program = 0;
    }
}

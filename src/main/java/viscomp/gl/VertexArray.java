package viscomp.gl;

import static com.jogamp.opengl.GL.GL_ARRAY_BUFFER;
import static com.jogamp.opengl.GL.GL_FLOAT;
import static com.jogamp.opengl.GL.GL_STATIC_DRAW;

import com.jogamp.opengl.GL3;

import java.nio.FloatBuffer;
import java.util.ArrayList;
import java.util.List;

/**
 * Vertex data as Lab 1 lays it out, in one call: one buffer holding each attribute after the other
 * ({@code glBufferData} to reserve it, one {@code glBufferSubData} per attribute) and the vertex array
 * object that points the program's attributes at it ({@code glGetAttribLocation},
 * {@code glEnableVertexAttribArray}, {@code glVertexAttribPointer}). For labs whose subject is not the
 * vertex data. An attribute the program does not use (location -1) is stored but not pointed to.
 *
 * <p>With no attributes it is only a vertex array object: core profile draws nothing without one, and a
 * shader that makes its vertices from {@code gl_VertexID} (a full-screen triangle) needs no buffer.
 */
public final class VertexArray {
    private final int vertexArray;
    private final int buffer; // 0 when there are no attributes
    private final int vertexCount;

    private VertexArray(int vertexArray, int buffer, int vertexCount) {
        this.vertexArray = vertexArray;
        this.buffer = buffer;
        this.vertexCount = vertexCount;
    }

    /** Starts a vertex array of {@code vertexCount} vertices. */
    public static Builder of(int vertexCount) {
        return new Builder(vertexCount);
    }

    public static final class Builder {
        private record Attribute(String name, int components, float[] values) {}

        private final int vertexCount;
        private final List<Attribute> attributes = new ArrayList<>();

        private Builder(int vertexCount) {
            if (vertexCount <= 0) throw new IllegalArgumentException("a vertex array needs vertices, not " + vertexCount);
            this.vertexCount = vertexCount;
        }

        /** Adds the attribute {@code name} (as the vertex shader spells it) with {@code components} floats a vertex. */
        public Builder attribute(String name, int components, float[] values) {
            if (values.length != components * vertexCount) {
                throw new IllegalArgumentException(name + ": expected " + components * vertexCount + " floats ("
                        + vertexCount + " vertices of " + components + ") but got " + values.length);
            }
            attributes.add(new Attribute(name, components, values));
            return this;
        }

        /** Makes the buffer and the vertex array for {@code program}; leaves the vertex array bound. */
        public VertexArray build(GL3 gl, int program) {
            int[] ids = new int[1];
            gl.glGenVertexArrays(1, ids, 0);
            int vao = ids[0];
            gl.glBindVertexArray(vao);
            if (attributes.isEmpty()) return new VertexArray(vao, 0, vertexCount);

            long total = 0;
            for (Attribute a : attributes) total += (long) a.values.length * Float.BYTES;
            gl.glGenBuffers(1, ids, 0);
            int vbo = ids[0];
            gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
            gl.glBufferData(GL_ARRAY_BUFFER, total, null, GL_STATIC_DRAW);
            long offset = 0;
            for (Attribute a : attributes) {
                long bytes = (long) a.values.length * Float.BYTES;
                gl.glBufferSubData(GL_ARRAY_BUFFER, offset, bytes, FloatBuffer.wrap(a.values));
                int location = gl.glGetAttribLocation(program, a.name);
                if (location >= 0) {
                    gl.glEnableVertexAttribArray(location);
                    gl.glVertexAttribPointer(location, a.components, GL_FLOAT, false, 0, offset);
                }
                offset += bytes;
            }
            return new VertexArray(vao, vbo, vertexCount);
        }
    }

    /** Draws every vertex as {@code primitive} (e.g. {@code GL_TRIANGLES}). */
    public void draw(GL3 gl, int primitive) {
        draw(gl, primitive, 0, vertexCount);
    }

    public void draw(GL3 gl, int primitive, int first, int count) {
        gl.glBindVertexArray(vertexArray);
        gl.glDrawArrays(primitive, first, count);
    }

    public int vertexCount() {
        return vertexCount;
    }

    /** Deletes the buffer and the vertex array. */
    public void delete(GL3 gl) {
        gl.glBindVertexArray(0);
        gl.glDeleteVertexArrays(1, new int[] {vertexArray}, 0);
        if (buffer != 0) gl.glDeleteBuffers(1, new int[] {buffer}, 0);
    }
}

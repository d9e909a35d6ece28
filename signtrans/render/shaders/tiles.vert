#version 330
// Screen tiles for the post-process pass, given in normalised device coordinates: only the
// tiles the avatar can cover are filtered.
in vec2 in_position;
out vec2 v_uv;

void main() {
    v_uv = in_position * 0.5 + 0.5;
    gl_Position = vec4(in_position, 0.0, 1.0);
}

#version 330
// Shadow-map and mask passes: depth (and a constant coverage value) only.
out vec4 f_color;

void main() {
    f_color = vec4(1.0);
}

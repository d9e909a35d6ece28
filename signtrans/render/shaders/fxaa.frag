#version 330
// Fast approximate anti-aliasing (after T. Lottes' FXAA, the compact "PC console" variant):
// where the luma of a pixel's neighbourhood shows an edge, blend along the edge direction.
// Used instead of multisampling on software rasterisers, where MSAA shades every sample.
// Works on the sRGB-encoded image, whose luma is perceptual.

uniform sampler2D u_image;
uniform vec2 u_texel;  // 1 / size

in vec2 v_uv;
out vec4 f_color;

const float EDGE_THRESHOLD = 1.0 / 8.0;
const float EDGE_THRESHOLD_MIN = 1.0 / 24.0;
const float SPAN_MAX = 8.0;
const float REDUCE_MUL = 1.0 / 8.0;
const float REDUCE_MIN = 1.0 / 128.0;

float luma(vec4 c) {
    return dot(c.rgb, vec3(0.299, 0.587, 0.114)) + (1.0 - c.a) * 0.5;
}

void main() {
    // Unfiltered fetches for the neighbourhood (cheap on a software rasteriser); filtered
    // taps only where an edge was found.
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 hi = textureSize(u_image, 0) - 1;
    vec4 m = texelFetch(u_image, p, 0);
    vec4 nw = texelFetch(u_image, clamp(p + ivec2(-1, -1), ivec2(0), hi), 0);
    vec4 ne = texelFetch(u_image, clamp(p + ivec2(1, -1), ivec2(0), hi), 0);
    vec4 sw = texelFetch(u_image, clamp(p + ivec2(-1, 1), ivec2(0), hi), 0);
    vec4 se = texelFetch(u_image, clamp(p + ivec2(1, 1), ivec2(0), hi), 0);
    float l_nw = luma(nw);
    float l_ne = luma(ne);
    float l_sw = luma(sw);
    float l_se = luma(se);
    float l_m = luma(m);
    float l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
    float l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));
    if (l_max - l_min < max(EDGE_THRESHOLD_MIN, l_max * EDGE_THRESHOLD)) {
        f_color = m;
        return;
    }
    vec2 dir = vec2(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
    float reduce = max((l_nw + l_ne + l_sw + l_se) * 0.25 * REDUCE_MUL, REDUCE_MIN);
    float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2(-SPAN_MAX), vec2(SPAN_MAX)) * u_texel;
    vec4 a = 0.5 * (texture(u_image, v_uv + dir * (1.0 / 3.0 - 0.5))
                    + texture(u_image, v_uv + dir * (2.0 / 3.0 - 0.5)));
    vec4 b = a * 0.5 + 0.25 * (texture(u_image, v_uv - dir * 0.5)
                               + texture(u_image, v_uv + dir * 0.5));
    float l_b = luma(b);
    vec4 res = (l_b < l_min || l_b > l_max) ? a : b;
    // With a transparent background the image is premultiplied (clear pixels are 0, 0, 0, 0).
    // A pixel whose neighbourhood is all opaque stays opaque even if a long edge tap reached
    // the background; the output is straight alpha.
    float inner = min(min(min(nw.a, ne.a), min(sw.a, se.a)), m.a);
    float alpha = inner >= 1.0 ? 1.0 : res.a;
    f_color = vec4(res.rgb / max(res.a, 1.0 / 255.0), alpha);
}

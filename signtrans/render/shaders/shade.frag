#version 330
// Key + fill + hemispheric ambient light in linear space, soft shadow of the key light by
// percentage-closer filtering, sRGB encoding on output (the framebuffer is plain RGBA8).
// SHADOWS is a compile-time switch: software rasterisers run both sides of a uniform branch.

uniform vec3 u_key_dir;      // unit, toward the light
uniform vec3 u_key_color;
uniform sampler2DShadow u_shadow_map;
uniform vec2 u_shadow_texel_uv;  // one shadow-map texel in texture coordinates

in vec3 v_world;
in vec3 v_normal;
flat in vec3 v_diffuse;   // the material's, linear (looked up per vertex: a per-pixel
flat in vec3 v_ambient;   // gather from a uniform array is slow on a software rasteriser)
flat in vec4 v_specular;  // rgb, a = shininess
in vec3 v_shadow;         // shadow-map coordinates (xy) and depth (z) of the offset point
in vec3 v_soft;           // ambient + fill light, linear
in vec3 v_half;           // key light's half vector (unnormalised)
#if SHADOWS
in float v_receive;       // how much of the shadow this point takes (less on the face)
#endif

out vec4 f_color;

vec3 to_srgb(vec3 c) {
    // The sRGB curve from three square roots (max error 0.02 of an 8-bit step); a
    // software rasteriser evaluates pow() as log2 + exp2 polynomials, several times slower.
    c = clamp(c, 0.0, 1.0);
    vec3 s1 = sqrt(c);
    vec3 s2 = sqrt(s1);
    vec3 s3 = sqrt(s2);
    vec3 curve = 0.64240382 * s1 + 0.7120685 * s2 - 0.33685291 * s3 - 0.01757671 * c;
    return mix(12.92 * c, curve, step(0.0031308, c));
}

float key_visibility() {
#if !SHADOWS
    return 1.0;
#else
    // v_shadow comes from the vertex shader: the light's projection is affine, so it
    // interpolates exactly, and a software rasteriser is spared a matrix per pixel.
    vec3 s = v_shadow;
    if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
    vec2 texel = u_shadow_texel_uv;
    float ref = s.z - 0.0015;
    // Four bilinear comparisons (each a 2x2 PCF in hardware) on a rotated grid: a 4x4 footprint.
    float v = texture(u_shadow_map, vec3(s.xy + texel * vec2(-1.5, -0.5), ref));
    v += texture(u_shadow_map, vec3(s.xy + texel * vec2(0.5, -1.5), ref));
    v += texture(u_shadow_map, vec3(s.xy + texel * vec2(1.5, 0.5), ref));
    v += texture(u_shadow_map, vec3(s.xy + texel * vec2(-0.5, 1.5), ref));
    return mix(1.0, v * 0.25, v_receive);
#endif
}

void main() {
    // Normals as the model stores them (Cal3D viewers light one-sided): winding, which the
    // binary loader may flip, plays no part.
    vec3 n = normalize(v_normal);
    vec3 base = v_diffuse;
    // The ambient and the wrapped fill are smooth in the normal: lit per vertex (v_soft).
    vec3 color = v_soft;

    float nk = dot(n, u_key_dir);
    if (nk > 0.0) {
        float vis = key_visibility();
        vec3 h = normalize(v_half);
        // Schlick's rational stand-in for pow(n·h, shininess), energy-normalised.
        float nh = max(dot(n, h), 0.0);
        float e = v_specular.a;
        float s = nh / (e - e * nh + nh) * (e + 8.0) / 25.13;
        color += vis * nk * u_key_color * (base + v_specular.rgb * s);
    }

    f_color = vec4(to_srgb(color), 1.0);
}

#version 330
// Linear blend skinning exactly as Cal3D's CalPhysique (reference/cal3d.md §8): weights as
// stored (never normalised), rotation-only normals, vertices without influences unchanged.
// Bone transforms arrive as the three rows of each (3, 4) matrix, so the numpy array uploads
// without a transpose.
//
// Two variants (compile-time, since a software rasteriser runs both sides of a branch):
// SKINNING 1 skins each vertex once per frame into a buffer by transform feedback (the shadow
// and colour passes both read it); SKINNING 0 draws already-posed vertices: those, or a
// CPU-skinned reference.

layout(std140) uniform Bones {
    vec4 bone_rows[3 * MAX_BONES];
};

layout(std140) uniform Materials {
    vec4 mat_diffuse[MAX_MATERIALS];   // linear rgb, a unused
    vec4 mat_ambient[MAX_MATERIALS];   // linear rgb
    vec4 mat_specular[MAX_MATERIALS];  // linear rgb, a = shininess
};

uniform mat4 u_view_proj;  // world -> clip (the camera's, or the key light's for shadows)
uniform mat4 u_light_view_proj;  // world -> the key light's shadow-map clip space
uniform vec3 u_key_dir;          // unit, toward the key light
uniform float u_shadow_texel;    // one shadow-map texel in world units (metres)
uniform vec3 u_eye;
uniform vec3 u_fill_dir;         // unit, toward the fill light
uniform vec3 u_fill_color;
uniform vec3 u_sky_color;        // hemispheric ambient from above
uniform vec3 u_ground_color;     // and from below
uniform float u_scale;     // the cfg's scale, applied after skinning as the Cal3D viewers do

in vec3 in_position;
in vec3 in_normal;
in ivec4 in_bones;
in vec4 in_weights;
#if INFLUENCES > 4
in ivec4 in_bones2;
in vec4 in_weights2;
#endif
in int in_material;

#if SKINNING
out vec3 tf_position;  // model space, unscaled: the posed vertex buffer
out vec3 tf_normal;
#else
out vec3 v_world;
out vec3 v_normal;
flat out vec3 v_diffuse;
flat out vec3 v_ambient;   // what the sky/ground light multiplies
flat out vec4 v_specular;
out vec3 v_shadow;
out vec3 v_soft;   // ambient + wrapped fill: smooth in the normal, so lit per vertex
out vec3 v_half;
#if SHADOWS
// How much of the key light's shadow each bone's vertices take (1 = all of it): the head
// takes less, so that a hand's shadow does not darken the eyes and mouth (they carry grammar).
uniform float u_shadow_receive[MAX_BONES];
out float v_receive;
#endif
#endif

#if !SKINNING && SHADOWS
float receive(int b, float w) {
    return b < 0 ? 0.0 : w * (u_shadow_receive[b] - 1.0);
}
#endif

void accumulate(int b, float w, vec4 p, vec3 n, inout vec3 pos, inout vec3 nrm) {
    if (b < 0) return;
    vec4 r0 = bone_rows[3 * b];
    vec4 r1 = bone_rows[3 * b + 1];
    vec4 r2 = bone_rows[3 * b + 2];
    pos += w * vec3(dot(r0, p), dot(r1, p), dot(r2, p));
    nrm += w * vec3(dot(r0.xyz, n), dot(r1.xyz, n), dot(r2.xyz, n));
}

void main() {
#if SKINNING
    vec3 pos = in_position;
    vec3 nrm = in_normal;
    // Influences are packed valid-first, so slot 0 < 0 means "no influences".
    if (in_bones.x >= 0) {
        vec4 p = vec4(in_position, 1.0);
        pos = vec3(0.0);
        nrm = vec3(0.0);
        accumulate(in_bones.x, in_weights.x, p, in_normal, pos, nrm);
        accumulate(in_bones.y, in_weights.y, p, in_normal, pos, nrm);
        accumulate(in_bones.z, in_weights.z, p, in_normal, pos, nrm);
        accumulate(in_bones.w, in_weights.w, p, in_normal, pos, nrm);
#if INFLUENCES > 4
        accumulate(in_bones2.x, in_weights2.x, p, in_normal, pos, nrm);
        accumulate(in_bones2.y, in_weights2.y, p, in_normal, pos, nrm);
        accumulate(in_bones2.z, in_weights2.z, p, in_normal, pos, nrm);
        accumulate(in_bones2.w, in_weights2.w, p, in_normal, pos, nrm);
#endif
    }
    tf_position = pos;
    tf_normal = nrm;
#else
    v_world = in_position * u_scale;
    v_normal = in_normal;
    v_diffuse = mat_diffuse[in_material].rgb;
    v_ambient = 0.5 * (mat_diffuse[in_material].rgb + mat_ambient[in_material].rgb);
    v_specular = vec4(mat_specular[in_material].rgb, max(mat_specular[in_material].a, 1.0));
    // Normal offset against shadow acne, larger at grazing angles to the light.
    vec3 n = normalize(in_normal);
    float offset = u_shadow_texel * (1.5 + 2.0 * (1.0 - max(dot(n, u_key_dir), 0.0)));
    vec4 lp = u_light_view_proj * vec4(v_world + n * offset, 1.0);
    v_shadow = lp.xyz / lp.w * 0.5 + 0.5;
#if SHADOWS
    // weights as stored sum to one: the blend of the bones' shares (1 without influences)
    v_receive = 1.0 + receive(in_bones.x, in_weights.x) + receive(in_bones.y, in_weights.y)
        + receive(in_bones.z, in_weights.z) + receive(in_bones.w, in_weights.w);
#endif
    vec3 ambient = mix(u_ground_color, u_sky_color, 0.5 + 0.5 * n.z) * v_ambient;
    // Wrapped fill light: soft, shadowless, so nothing goes fully black.
    float nf = max((dot(n, u_fill_dir) + 0.3) / 1.3, 0.0);
    v_soft = ambient + nf * u_fill_color * v_diffuse;
    v_half = u_key_dir + normalize(u_eye - v_world);
    gl_Position = u_view_proj * vec4(v_world, 1.0);
#endif
}

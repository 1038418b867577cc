// Module: osgShaderFX::MorphGeometry, vertex stage: the morph as a function any program can call.
// A program whose vertex shader is composed with this file (osgShaderFX::createShader(..., {"MorphGeometry.glsl"}))
// and calls sfx_morph(vertex, normal) before using them morphs every MorphGeometry drawn under it:
// the geometry sets SFX_MORPH and its uniforms; under no MorphGeometry the function does nothing.
// Inputs: gl_VertexID (the vertex's index in the arrays). Uniforms (set by MorphGeometry):
// sfx_morphPositions / sfx_morphNormals (texture buffers: target i, vertex v at i * count + v), and the
// targets of non-zero weight, in order: sfx_morphActiveCount of them, the k-th starting at texel
// sfx_morphStarts[k] with weight sfx_morphWeights[k]; under SFX_MORPH_PACKED the targets packed, below, with
// their weights in sfx_morphPackedWeights. Outputs: the morphed vertex and normal.
#pragma import_defines(SFX_MORPH, SFX_MORPH_TARGETS, SFX_MORPH_NORMALS, SFX_MORPH_PACKED)

#ifdef SFX_MORPH
// The lists' length: the most targets of non-zero weight at once (MorphGeometry counts them from its weights
// and mode); 0 leaves the blend out.
#ifndef SFX_MORPH_TARGETS
#define SFX_MORPH_TARGETS 1
#endif

#if SFX_MORPH_TARGETS > 0 && defined(SFX_MORPH_PACKED)
// Packed (4 or more targets, all weighted at once: STATIC and TIME_DRIVEN): the targets in groups of
// K = SFX_MORPH_PACKED, vertex v's group g in texels (3 v G + 3 g) on, one an axis, the group's k-th target in
// lane k: K = 8 halves two to a 32-bit lane (RGBA32UI, the even one low; each target's scaled by a power of
// two, which its weight carries back), or K = 4 floats (RGBA32F). Weight of the group's k-th target:
// sfx_morphPackedWeights[g K / 4 + k / 4][k % 4]. So 8 targets take 3 fetches a vertex in halves, 6 in
// floats, against 8 one a target.
#define SFX_MORPH_GROUPS ((SFX_MORPH_TARGETS + SFX_MORPH_PACKED - 1) / SFX_MORPH_PACKED)
#if SFX_MORPH_PACKED == 8
#define SFX_MORPH_SAMPLER usamplerBuffer
#else
#define SFX_MORPH_SAMPLER samplerBuffer
#endif
uniform SFX_MORPH_SAMPLER sfx_morphPositions;
uniform vec4 sfx_morphPackedWeights[SFX_MORPH_GROUPS * SFX_MORPH_PACKED / 4];
#ifdef SFX_MORPH_NORMALS
uniform SFX_MORPH_SAMPLER sfx_morphNormals;
#endif

#if SFX_MORPH_PACKED == 8
// Two halves of a 32-bit lane, the low one first: each one's sign, exponent and mantissa moved to a float's
// places and rebased by 2^112, exact for every normal half. A subnormal one becomes a float subnormal, which
// llvmpipe flushes to 0: MorphGeometry scales each target to the top of the half's range, so those are below
// 2^-29 of the target's largest component. On llvmpipe unpackHalf2x16 cost 2.22 against 1.41 times the plain
// mesh for 32 targets at 1M vertices, and these few integer operations nearly nothing (1.39 unconverted).
vec2 sfx_morphHalfPair(uint u)
{
    uvec2 bits = uvec2(((u & 0x7fffu) << 13) | ((u & 0x8000u) << 16), ((u >> 3) & 0x0fffe000u) | (u & 0x80000000u));
    return uintBitsToFloat(bits) * 5.192296858534828e33; // 2^112
}

vec4 sfx_morphHalves(uint low, uint high)
{
    return vec4(sfx_morphHalfPair(low), sfx_morphHalfPair(high));
}

// One axis of a group: its 8 components against their weights.
float sfx_morphAxis(uvec4 q, vec4 w0, vec4 w1)
{
    return dot(sfx_morphHalves(q.x, q.y), w0) + dot(sfx_morphHalves(q.z, q.w), w1);
}
#endif

// sum_i w_i d_i over the packed targets of `buffer`.
vec3 sfx_morphPackedSum(SFX_MORPH_SAMPLER buffer)
{
    vec3 sum = vec3(0.0);
    int first = gl_VertexID * 3 * SFX_MORPH_GROUPS;
    for (int g = 0; g < SFX_MORPH_GROUPS; ++g)
    {
        int texel = first + 3 * g;
#if SFX_MORPH_PACKED == 8
        vec4 w0 = sfx_morphPackedWeights[2 * g], w1 = sfx_morphPackedWeights[2 * g + 1];
        sum += vec3(sfx_morphAxis(texelFetch(buffer, texel), w0, w1), sfx_morphAxis(texelFetch(buffer, texel + 1), w0, w1),
                    sfx_morphAxis(texelFetch(buffer, texel + 2), w0, w1));
#else
        vec4 w = sfx_morphPackedWeights[g];
        sum += vec3(dot(texelFetch(buffer, texel), w), dot(texelFetch(buffer, texel + 1), w),
                    dot(texelFetch(buffer, texel + 2), w));
#endif
    }
    return sum;
}
#elif SFX_MORPH_TARGETS > 0
uniform samplerBuffer sfx_morphPositions;
uniform int sfx_morphActiveCount;
uniform int sfx_morphStarts[SFX_MORPH_TARGETS];
uniform float sfx_morphWeights[SFX_MORPH_TARGETS];
#ifdef SFX_MORPH_NORMALS
uniform samplerBuffer sfx_morphNormals;
#endif
#endif

// p = p0 + sum_i w_i d_i; normals likewise (unnormalised: whoever uses one normalises it).
void sfx_morph(inout vec4 vertex, inout vec3 normal)
{
    vec3 position = vertex.xyz / vertex.w;
    vec3 blended = normal;
#if SFX_MORPH_TARGETS > 0 && defined(SFX_MORPH_PACKED)
    position += sfx_morphPackedSum(sfx_morphPositions);
#ifdef SFX_MORPH_NORMALS
    blended += sfx_morphPackedSum(sfx_morphNormals);
#endif
#elif SFX_MORPH_TARGETS > 0
    // Only the targets of non-zero weight are in the lists, so those at weight 0 cost nothing: a sequence
    // touches two at a time, a static morph at weight 0 none (a branch on the weight would not do: llvmpipe
    // fetches on both sides of it; and lists as long as every target cost llvmpipe per vertex even unread).
    for (int k = 0; k < SFX_MORPH_TARGETS; ++k)
    {
        if (k >= sfx_morphActiveCount) break;
        float w = sfx_morphWeights[k];
        int texel = sfx_morphStarts[k] + gl_VertexID;
        position += w * texelFetch(sfx_morphPositions, texel).xyz;
#ifdef SFX_MORPH_NORMALS
        blended += w * texelFetch(sfx_morphNormals, texel).xyz;
#endif
    }
#endif
    // Normals that cancel (n and -n at weight 0.5) keep the base normal.
    if (dot(blended, blended) >= 1e-12) normal = blended;
    vertex = vec4(position, 1.0);
}
#else
void sfx_morph(inout vec4 vertex, inout vec3 normal)
{
}
#endif

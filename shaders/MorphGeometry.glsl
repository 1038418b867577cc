// Module: osgShaderFX::MorphGeometry, vertex stage: the morph as a function any program can call.
// A program whose vertex shader is composed with this file (osgShaderFX::createShader(..., {"MorphGeometry.glsl"}))
// and calls sfx_morph(vertex, normal) before using them morphs every MorphGeometry drawn under it:
// the geometry sets SFX_MORPH and its uniforms; under no MorphGeometry the function does nothing.
// Inputs: gl_VertexID (the vertex's index in the arrays). Uniforms (set by MorphGeometry):
// sfx_morphPositions / sfx_morphNormals (texture buffers: target i, vertex v at i * count + v), and the
// targets of non-zero weight, in order: sfx_morphActiveCount of them, the k-th starting at texel
// sfx_morphStarts[k] with weight sfx_morphWeights[k]. Outputs: the morphed vertex and normal.
#pragma import_defines(SFX_MORPH, SFX_MORPH_TARGETS, SFX_MORPH_NORMALS)

#ifdef SFX_MORPH
// The lists' length: the most targets of non-zero weight at once (MorphGeometry counts them from its weights
// and mode); 0 leaves the blend out.
#ifndef SFX_MORPH_TARGETS
#define SFX_MORPH_TARGETS 1
#endif

#if SFX_MORPH_TARGETS > 0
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
#if SFX_MORPH_TARGETS > 0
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

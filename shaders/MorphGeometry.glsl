// Module: osgShaderFX::MorphGeometry, vertex stage: the morph as a function any program can call.
// A program whose vertex shader is composed with this file (osgShaderFX::createShader(..., {"MorphGeometry.glsl"}))
// and calls sfx_morph(vertex, normal) before using them morphs every MorphGeometry drawn under it:
// the geometry sets SFX_MORPH and its uniforms; under no MorphGeometry the function does nothing.
// Inputs: gl_VertexID (the vertex's index in the arrays). Uniforms (set by MorphGeometry):
// sfx_morphPositions / sfx_morphNormals (texture buffers: target i, vertex v at i * count + v),
// sfx_morphWeights[SFX_MORPH_TARGETS], sfx_morphVertexCount. Outputs: the morphed vertex and normal.
#pragma import_defines(SFX_MORPH, SFX_MORPH_TARGETS, SFX_MORPH_NORMALS)

#ifdef SFX_MORPH
#ifndef SFX_MORPH_TARGETS
#define SFX_MORPH_TARGETS 1
#endif

uniform samplerBuffer sfx_morphPositions;
uniform float sfx_morphWeights[SFX_MORPH_TARGETS];
uniform int sfx_morphVertexCount;
#ifdef SFX_MORPH_NORMALS
uniform samplerBuffer sfx_morphNormals;
#endif

// p = p0 + sum_i w_i d_i; normals likewise (unnormalised: whoever uses one normalises it).
void sfx_morph(inout vec4 vertex, inout vec3 normal)
{
    vec3 position = vertex.xyz / vertex.w;
    vec3 blended = normal;
    for (int i = 0; i < SFX_MORPH_TARGETS; ++i)
    {
        float w = sfx_morphWeights[i];
        // Targets at weight 0 cost no fetch: a sequence touches two at a time.
        if (w != 0.0)
        {
            int texel = i * sfx_morphVertexCount + gl_VertexID;
            position += w * texelFetch(sfx_morphPositions, texel).xyz;
#ifdef SFX_MORPH_NORMALS
            blended += w * texelFetch(sfx_morphNormals, texel).xyz;
#endif
        }
    }
    // Normals that cancel (n and -n at weight 0.5) keep the base normal.
    if (dot(blended, blended) >= 1e-12) normal = blended;
    vertex = vec4(position, 1.0);
}
#else
void sfx_morph(inout vec4 vertex, inout vec3 normal)
{
}
#endif

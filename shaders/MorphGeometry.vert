// Stage: vertex, osgShaderFX::MorphGeometry. p = p0 + sum_i w_i d_i; normals likewise, renormalised.
// Inputs: sfx_Vertex, sfx_Normal, sfx_Color, gl_VertexID (the vertex's index in the arrays).
// Uniforms: sfx_morphPositions / sfx_morphNormals (texture buffers: target i, vertex v at i * count + v),
// sfx_morphWeights[SFX_MORPH_TARGETS], sfx_morphVertexCount.
// Outputs: sfx_eyeNormal, sfx_color. Tests only, never set by the library: SFX_MORPH_DEBUG_POSITIONS
// (or _NORMALS) draws vertex v as a point at pixel v carrying its morphed position (or object-space normal).
#pragma import_defines(SFX_MORPH_TARGETS, SFX_MORPH_NORMALS, SFX_MORPH_VERTEX_COLORS, SFX_MORPH_DEBUG_POSITIONS, SFX_MORPH_DEBUG_NORMALS)

#ifndef SFX_MORPH_TARGETS
#define SFX_MORPH_TARGETS 1
#endif

uniform samplerBuffer sfx_morphPositions;
uniform float sfx_morphWeights[SFX_MORPH_TARGETS];
uniform int sfx_morphVertexCount;
#ifdef SFX_MORPH_NORMALS
uniform samplerBuffer sfx_morphNormals;
#endif
#if defined(SFX_MORPH_DEBUG_POSITIONS) || defined(SFX_MORPH_DEBUG_NORMALS)
#define SFX_MORPH_DEBUG
uniform ivec2 sfx_debugSize;
out vec3 sfx_debugValue;
#endif

out vec3 sfx_eyeNormal;
out vec4 sfx_color;

void main()
{
    vec3 position = sfx_Vertex.xyz;
    vec3 normal = sfx_Normal;
    for (int i = 0; i < SFX_MORPH_TARGETS; ++i)
    {
        float w = sfx_morphWeights[i];
        // Targets at weight 0 cost no fetch: a sequence touches two at a time.
        if (w != 0.0)
        {
            int texel = i * sfx_morphVertexCount + gl_VertexID;
            position += w * texelFetch(sfx_morphPositions, texel).xyz;
#ifdef SFX_MORPH_NORMALS
            normal += w * texelFetch(sfx_morphNormals, texel).xyz;
#endif
        }
    }
    // Normals that cancel (n and -n at weight 0.5) keep the base normal.
    if (dot(normal, normal) < 1e-12) normal = sfx_Normal;
    sfx_eyeNormal = sfx_NormalMatrix * normal;
#ifdef SFX_MORPH_VERTEX_COLORS
    sfx_color = sfx_Color;
#else
    sfx_color = vec4(1.0);
#endif
#ifdef SFX_MORPH_DEBUG
#ifdef SFX_MORPH_DEBUG_NORMALS
    sfx_debugValue = normal;
#else
    sfx_debugValue = position;
#endif
    vec2 pixel = vec2(gl_VertexID % sfx_debugSize.x, gl_VertexID / sfx_debugSize.x) + 0.5;
    gl_Position = vec4(pixel / vec2(sfx_debugSize) * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
#else
    gl_Position = sfx_ModelViewProjectionMatrix * vec4(position, 1.0);
#endif
}

// osgShaderFX prelude, vertex stage: written in by osgShaderFX::composeShaderSource().
// Inputs: OSG's vertex attributes and matrices, renamed sfx_*. In OSG's compatibility
// mode these are the gl_ built-ins; with vertex attribute aliasing or modelview and
// projection uniforms on, osg::State rewrites the gl_ names on these lines into its
// osg_ attributes and uniforms, so one body serves both modes.
#define sfx_Vertex gl_Vertex
#define sfx_Normal gl_Normal
#define sfx_Color gl_Color
#define sfx_MultiTexCoord0 gl_MultiTexCoord0
#define sfx_MultiTexCoord1 gl_MultiTexCoord1
#define sfx_MultiTexCoord2 gl_MultiTexCoord2
#define sfx_MultiTexCoord3 gl_MultiTexCoord3
#define sfx_MultiTexCoord4 gl_MultiTexCoord4
#define sfx_MultiTexCoord5 gl_MultiTexCoord5
#define sfx_MultiTexCoord6 gl_MultiTexCoord6
#define sfx_MultiTexCoord7 gl_MultiTexCoord7
#define sfx_ModelViewMatrix gl_ModelViewMatrix
#define sfx_ProjectionMatrix gl_ProjectionMatrix
#define sfx_ModelViewProjectionMatrix gl_ModelViewProjectionMatrix
#define sfx_NormalMatrix gl_NormalMatrix
#define sfx_FogCoord gl_FogCoord

// Texture coordinate 0 of a vertex (object-space `vertex`, eye-space position p and unit normal n) as fixed
// function makes it under the osg::TexGen on unit 0 (OpenGL 2.1, section 2.11.4), before the texture matrix:
// SFX_TEXGEN 1 OBJECT_LINEAR, 2 EYE_LINEAR (the planes as OSG applied them, gl_ObjectPlane and gl_EyePlane,
// in both GL modes: OSG's GL2 build applies TexGen through glTexGen, and a GL3 build has no TexGen), 3
// SPHERE_MAP, 4 NORMAL_MAP, 5 REFLECTION_MAP; without it the vertex's own coordinate.
#pragma import_defines(SFX_TEXGEN)
vec4 sfx_texCoord0Of(vec4 vertex, vec3 p, vec3 n)
{
#if !defined(SFX_TEXGEN)
    return sfx_MultiTexCoord0;
#elif SFX_TEXGEN == 1
    return vec4(dot(gl_ObjectPlaneS[0], vertex), dot(gl_ObjectPlaneT[0], vertex), dot(gl_ObjectPlaneR[0], vertex),
                dot(gl_ObjectPlaneQ[0], vertex));
#elif SFX_TEXGEN == 2
    vec4 e = vec4(p, 1.0);
    return vec4(dot(gl_EyePlaneS[0], e), dot(gl_EyePlaneT[0], e), dot(gl_EyePlaneR[0], e), dot(gl_EyePlaneQ[0], e));
#else
    vec3 r = reflect(sfx_safeNormalize(p), n);
#if SFX_TEXGEN == 3
    // Only s and t are generated; r and q stay the vertex's own.
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return vec4(r.x / max(m, 1e-30) + 0.5, r.y / max(m, 1e-30) + 0.5, sfx_MultiTexCoord0.zw);
#elif SFX_TEXGEN == 4
    return vec4(n, sfx_MultiTexCoord0.w);
#else
    return vec4(r, sfx_MultiTexCoord0.w);
#endif
#endif
}

// The fog coordinate of a vertex at eye-space point p (OpenGL 2.1, section 3.10), for Fog.glsl: the
// eye-plane z, whose absolute value Fog.glsl takes per fragment (z is linear across a triangle, so it
// interpolates and clips exactly where |z| would not: a ground reaching behind the eye), the distance |p|
// under osg::Fog's setUseRadialFog (SFX_FOG_RADIAL), or the vertex's own fog coordinate under its
// FOG_COORDINATE source (SFX_FOG_COORDINATE). Under SFX_FOG (src/osgShaderFX/kit/Fog.h) an effect's
// vertex stage writes it to sfx_fogCoord.
#pragma import_defines(SFX_FOG, SFX_FOG_COORDINATE, SFX_FOG_RADIAL)
#ifdef SFX_FOG
out float sfx_fogCoord;
#endif
float sfx_fogCoordinateOf(vec3 p)
{
#if defined(SFX_FOG_COORDINATE)
    return sfx_FogCoord;
#elif defined(SFX_FOG_RADIAL)
    return length(p);
#else
    return p.z;
#endif
}

// The shadow map coordinates of a vertex at eye-space point p, for Shadow.glsl: under SFX_SHADOW
// (src/osgShaderFX/kit/Shadow.h) the eye-linear TexGen an osgShadow technique sets on the map's unit
// (SFX_SHADOW_UNIT0, and SFX_SHADOW_UNIT1 for a second map), from gl_EyePlane as OSG applied it (in
// both GL modes, as sfx_texCoord0Of's). Without SFX_SHADOW nothing: an effect's vertex stage calls it
// unconditionally.
#pragma import_defines(SFX_SHADOW, SFX_SHADOW_UNIT0, SFX_SHADOW_UNIT1)
#ifdef SFX_SHADOW
out vec4 sfx_shadowCoord0;
#ifdef SFX_SHADOW_UNIT1
out vec4 sfx_shadowCoord1;
#endif
vec4 sfx_eyeLinear(int unit, vec3 p)
{
    vec4 e = vec4(p, 1.0);
    return vec4(dot(gl_EyePlaneS[unit], e), dot(gl_EyePlaneT[unit], e), dot(gl_EyePlaneR[unit], e),
                dot(gl_EyePlaneQ[unit], e));
}
#endif
void sfx_shadowCoordinates(vec3 p)
{
#ifdef SFX_SHADOW
    sfx_shadowCoord0 = sfx_eyeLinear(SFX_SHADOW_UNIT0, p);
#ifdef SFX_SHADOW_UNIT1
    sfx_shadowCoord1 = sfx_eyeLinear(SFX_SHADOW_UNIT1, p);
#endif
#endif
}

// The eye-space position `eye` as fixed function clips it against the user's clip planes (an osg::ClipNode:
// glClipPlane's planes are in eye space; GLSL clips against gl_ClipVertex, and without it clipping is
// undefined: Mesa takes gl_Position, in clip space, and cuts elsewhere). Under SFX_CLIP (a clip plane on
// where the effect draws, src/osgShaderFX/kit/DrawState.h) an effect's vertex stage calls it; both GL modes
// (OSG's GL2 build applies osg::ClipPlane through glClipPlane).
#pragma import_defines(SFX_CLIP)
void sfx_clip(vec4 eye)
{
#ifdef SFX_CLIP
    gl_ClipVertex = eye;
#endif
}

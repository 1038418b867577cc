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

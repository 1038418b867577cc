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

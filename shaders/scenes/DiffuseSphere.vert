// Stage: vertex. The harness's reference program (src/scenes/DiffuseSphere.cpp).
// Inputs: sfx_Vertex, sfx_Normal. Uniforms: osg_ViewMatrix (per view, from osgUtil::SceneView),
// sfx_lightDirection (world space, towards the light).
// Outputs: sfx_eyeNormal, sfx_eyeLight (eye space, unnormalised).
uniform mat4 osg_ViewMatrix;
uniform vec3 sfx_lightDirection;

out vec3 sfx_eyeNormal;
out vec3 sfx_eyeLight;

void main()
{
    sfx_eyeNormal = sfx_NormalMatrix * sfx_Normal;
    sfx_eyeLight = mat3(osg_ViewMatrix) * sfx_lightDirection;
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}

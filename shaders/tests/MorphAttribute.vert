// Stage: vertex. Benchmark program: MorphGeometry's blend for one target read from a
// vertex attribute (slot 6) instead of the texture buffer, to choose the GPU path by measurement.
// Inputs: sfx_Vertex, sfx_Normal, sfx_morphTarget (displacement). Uniforms: sfx_morphWeight.
// Outputs: sfx_eyeNormal, sfx_color (as MorphGeometry.vert, for MorphGeometry.frag).
in vec3 sfx_morphTarget;
uniform float sfx_morphWeight;

out vec3 sfx_eyeNormal;
out vec4 sfx_color;

void main()
{
    sfx_eyeNormal = sfx_NormalMatrix * sfx_Normal;
    sfx_color = vec4(1.0);
    gl_Position = sfx_ModelViewProjectionMatrix * vec4(sfx_Vertex.xyz + sfx_morphWeight * sfx_morphTarget, 1.0);
}

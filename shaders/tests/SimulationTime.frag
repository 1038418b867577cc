// Stage: fragment. Test program: shows that the renderer's per-frame simulation time reaches shaders.
// Uniforms: osg_SimulationTime (per view, from osgUtil::SceneView).
// Outputs: gl_FragColor = (fract(time), fract(time / 10), 0, 1).
uniform float osg_SimulationTime;

void main()
{
    gl_FragColor = vec4(fract(osg_SimulationTime), fract(osg_SimulationTime * 0.1), 0.0, 1.0);
}

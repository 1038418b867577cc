/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_sphere: the harness's reference scene, a sphere lit by a
 * per-fragment Lambert program that osgShaderFX::loadShader() builds for both
 * GL modes.
 */
#include "DiffuseSphere.h"
#include "ExampleMain.h"

int main(int argc, char** argv)
{
    using namespace osgShaderFX;
    return examples::runExample(argc, argv,
                                "A sphere lit by a per-fragment diffuse program (the harness's reference scene).",
                                [](osg::ArgumentParser&) { return scenes::createDiffuseSphere(); });
}

/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_showcase: the three effects composed in one scene (ShowcaseScene.h): grass on a terrain,
 * anisotropic ornaments, a morph lit anisotropically.
 *
 *   osgshaderfx_showcase [--count N] [--offscreen OUT.png --time SECONDS] [--write scene.osgt]
 */
#include "ExampleMain.h"
#include "ShowcaseScene.h"

#include <osgDB/WriteFile>

#include <iostream>

int main(int argc, char** argv)
{
    using namespace osgShaderFX;
    return examples::runExample(argc, argv, "The three effects composed: grass on a terrain, ornaments, a morph.",
                                [](osg::ArgumentParser& arguments) -> osg::ref_ptr<osg::Node> {
                                    unsigned int count = 9000;
                                    arguments.read("--count", count);
                                    osg::ref_ptr<osg::Node> scene = scenes::createShowcaseScene(count);
                                    std::string out;
                                    if (arguments.read("--write", out) && !osgDB::writeNodeFile(*scene, out))
                                    {
                                        std::cerr << "osgshaderfx_showcase: could not write " << out << std::endl;
                                        return nullptr;
                                    }
                                    return scene;
                                });
}

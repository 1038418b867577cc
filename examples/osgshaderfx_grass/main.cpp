/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_grass: the thesis's wind-swept field, one draw per tile.
 *
 *   osgshaderfx_grass [--count N] [--ground model.osgt] [--ball] [--offscreen OUT.png --time SECONDS]
 *                     [--write scene.osgt]
 *
 * --ball rolls a ball through the field, and the blades yield to it.
 */
#include "ExampleMain.h"
#include "GrassScene.h"

#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <iostream>

int main(int argc, char** argv)
{
    using namespace osgShaderFX;
    return examples::runExample(argc, argv, "A field of crossed-quad grass objects swaying in a sum-of-sines wind.",
                                [](osg::ArgumentParser& arguments) -> osg::ref_ptr<osg::Node> {
                                    unsigned int count = 6000;
                                    arguments.read("--count", count);
                                    std::string groundFile, out;
                                    osg::ref_ptr<osg::Node> ground;
                                    if (arguments.read("--ground", groundFile))
                                    {
                                        ground = osgDB::readRefNodeFile(groundFile);
                                        if (!ground)
                                        {
                                            std::cerr << "osgshaderfx_grass: could not read the ground model "
                                                      << groundFile << std::endl;
                                            return nullptr;
                                        }
                                    }
                                    osg::ref_ptr<GrassField> field = scenes::createGrassScene(count, ground.get());
                                    osg::ref_ptr<osg::Group> root = new osg::Group;
                                    if (ground) root->addChild(ground.get());
                                    root->addChild(field.get());
                                    if (arguments.read("--ball")) root->addChild(scenes::createRollingBall(*field));
                                    if (arguments.read("--write", out) && !osgDB::writeNodeFile(*root, out))
                                    {
                                        std::cerr << "osgshaderfx_grass: could not write " << out << std::endl;
                                        return nullptr;
                                    }
                                    return root;
                                });
}

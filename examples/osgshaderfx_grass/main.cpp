/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_grass: the thesis's wind-swept field, one draw per tile.
 *
 *   osgshaderfx_grass [--count N] [--ground model.osgt] [--ball] [--area METRES [--fly]]
 *                     [--offscreen OUT.png --time SECONDS] [--write scene.osgt]
 *
 * --ball rolls a ball through the field, and the blades yield to it. --area makes a paged field that many
 * metres square at 50 blades per m^2, seen from 1.5 m above it; --fly carries the view across it at 50 m/s.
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
                                    double area = 0.0;
                                    if (arguments.read("--area", area))
                                    {
                                        const bool fly = arguments.read("--fly");
                                        if (!(area > 0.0 && area <= 2e6))
                                        {
                                            std::cerr << "osgshaderfx_grass: --area must be 0..2e6 m" << std::endl;
                                            return nullptr;
                                        }
                                        osg::ref_ptr<osg::Node> terrain = scenes::createGrassTerrain(area, fly);
                                        if (arguments.read("--write", out) && !osgDB::writeNodeFile(*terrain, out))
                                        {
                                            std::cerr << "osgshaderfx_grass: could not write " << out << std::endl;
                                            return nullptr;
                                        }
                                        return terrain;
                                    }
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

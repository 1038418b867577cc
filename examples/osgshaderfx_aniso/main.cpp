/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_aniso: the thesis's anisotropic ornaments side by side: per
 * vertex (Blinn-Phong table), per pixel from the strand table, per pixel exact.
 *
 *   osgshaderfx_aniso [--offscreen OUT.png] [--exponent N] [--write scene.osgt]
 */
#include "AnisotropicScene.h"
#include "ExampleMain.h"

#include <osgDB/WriteFile>

#include <iostream>

int main(int argc, char** argv)
{
    using namespace osgShaderFX;
    return examples::runExample(argc, argv,
                                "Anisotropic ornaments: per vertex, per pixel from a table, per pixel exact.",
                                [](osg::ArgumentParser& arguments) -> osg::ref_ptr<osg::Node> {
                                    osg::ref_ptr<osg::Group> scene = scenes::createAnisotropicScene();
                                    float exponent = 0.0f;
                                    if (arguments.read("--exponent", exponent))
                                    {
                                        for (unsigned int i = 0; i < scene->getNumChildren(); ++i)
                                        {
                                            osg::Group* transform = scene->getChild(i)->asGroup();
                                            if (auto* effect = dynamic_cast<AnisotropicEffect*>(transform->getChild(0)))
                                                effect->setExponent(exponent);
                                        }
                                    }
                                    std::string file;
                                    if (arguments.read("--write", file) && !osgDB::writeNodeFile(*scene, file))
                                    {
                                        std::cerr << "osgshaderfx_aniso: could not write " << file << std::endl;
                                        return nullptr;
                                    }
                                    return scene;
                                });
}

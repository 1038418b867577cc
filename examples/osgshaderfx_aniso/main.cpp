/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_aniso: the thesis's anisotropic ornaments side by side: per
 * vertex (Blinn-Phong table), per pixel from the strand table, per pixel exact;
 * below them the models beyond the strands: a tuft of hair cards (HAIR) and a
 * brushed disc (GGX).
 *
 *   osgshaderfx_aniso [--offscreen OUT.png] [--exponent N] [--write scene.osgt]
 *                     [--write-models models.osgt]
 *
 * --exponent sets the ornaments' exponent; --write writes the ornaments,
 * --write-models the hair and the disc.
 */
#include "AnisotropicScene.h"
#include "ExampleMain.h"

#include <osg/MatrixTransform>
#include <osgDB/WriteFile>

#include <iostream>

int main(int argc, char** argv)
{
    using namespace osgShaderFX;
    return examples::runExample(
        argc, argv,
        "Anisotropic ornaments: per vertex, per pixel from a table, per pixel exact; below, hair (HAIR) and a "
        "brushed disc (GGX).",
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
            osg::ref_ptr<osg::Group> models = scenes::createAnisotropicModelsScene();
            if (arguments.read("--write-models", file) && !osgDB::writeNodeFile(*models, file))
            {
                std::cerr << "osgshaderfx_aniso: could not write " << file << std::endl;
                return nullptr;
            }
            osg::ref_ptr<osg::Group> root = new osg::Group;
            root->addChild(scene.get());
            osg::ref_ptr<osg::MatrixTransform> below = new osg::MatrixTransform(osg::Matrix::translate(0.0, 0.0, -2.6));
            below->addChild(models.get());
            root->addChild(below.get());
            return root;
        });
}

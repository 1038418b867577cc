/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_morph: a sphere morphing into a box and back on the GPU, the
 * box target projected from the sphere's centre (the thesis's method); or
 * the first geometry of A morphing onto model B.
 *
 *   osgshaderfx_morph [A.osgt B.osgt] [--offscreen OUT.png --time SECONDS] [--write scene.osgt]
 */
#include "ExampleMain.h"
#include "MorphScene.h"

#include <osg/Geode>
#include <osg/NodeVisitor>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <iostream>

namespace {

class FirstGeometry : public osg::NodeVisitor
{
public:
    FirstGeometry() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Geometry& geometry) override
    {
        if (!found) found = &geometry;
    }
    osg::Geometry* found = nullptr;
};

} // namespace

int main(int argc, char** argv)
{
    using namespace osgShaderFX;
    return examples::runExample(argc, argv, "GPU morphing between a shape and a target projected onto another model.",
                                [](osg::ArgumentParser& arguments) -> osg::ref_ptr<osg::Node> {
                                    osg::ref_ptr<osg::Node> scene;
                                    std::string out;
                                    const bool write = arguments.read("--write", out);
                                    std::vector<std::string> files;
                                    for (int i = 1; i < arguments.argc(); ++i)
                                        if (!arguments.isOption(i)) files.push_back(arguments[i]);
                                    if (files.size() == 2)
                                    {
                                        osg::ref_ptr<osg::Node> a = osgDB::readRefNodeFile(files[0]),
                                                                b = osgDB::readRefNodeFile(files[1]);
                                        FirstGeometry first;
                                        if (a) a->accept(first);
                                        if (!first.found || !b)
                                        {
                                            std::cerr << "osgshaderfx_morph: need a geometry in " << files[0]
                                                      << " and a model in " << files[1] << std::endl;
                                            return nullptr;
                                        }
                                        for (const std::string& f : files) arguments.remove(arguments.find(f));
                                        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
                                        geode->addDrawable(scenes::createProjectedMorph(*first.found, *b).get());
                                        scene = geode;
                                    }
                                    else if (files.empty())
                                        scene = scenes::createMorphScene();
                                    else
                                    {
                                        std::cerr << "osgshaderfx_morph: give two models (source and target) or none"
                                                  << std::endl;
                                        return nullptr;
                                    }
                                    if (write && !osgDB::writeNodeFile(*scene, out))
                                    {
                                        std::cerr << "osgshaderfx_morph: could not write " << out << std::endl;
                                        return nullptr;
                                    }
                                    return scene;
                                });
}

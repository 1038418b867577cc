// Consumer of an installed osgShaderFX: exits 0 only when the headers, the
// library and the serializer plugin it was built against all agree.
#include <osgShaderFX/ShaderLoader.h>
#include <osgShaderFX/Version.h>

#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include <cstring>
#include <iostream>

int main()
{
    if (std::strcmp(osgShaderFX::getVersion(), OSGSHADERFX_VERSION_STRING) != 0)
    {
        std::cerr << "header says " << OSGSHADERFX_VERSION_STRING << ", library " << osgShaderFX::getVersion() << "\n";
        return 1;
    }
    osg::ref_ptr<osg::Shader> shader =
        osgShaderFX::loadShader(osg::Shader::FRAGMENT, "Consumer.frag", "void main() { gl_FragColor = vec4(1.0); }\n");
    if (!shader || shader->getShaderSource().find(osgShaderFX::getGlslVersionLine()) != 0)
    {
        std::cerr << "loadShader did not compose the shader\n";
        return 1;
    }
    const std::string plugin = std::string(CONSUMER_PLUGIN_DIR) + "/osgdb_serializers_osgshaderfx.so";
    if (osgDB::Registry::instance()->loadLibrary(plugin) == osgDB::Registry::NOT_LOADED)
    {
        std::cerr << "could not load " << plugin << "\n";
        return 1;
    }
    std::cout << osgShaderFX::getLibraryName() << " " << osgShaderFX::getVersion() << ", plugin " << plugin << "\n";
    return 0;
}

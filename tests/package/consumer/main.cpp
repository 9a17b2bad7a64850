// Renders the middle of a morph between two meshes made in memory, through the installed library.
#include <cstdio>
#include <vector>

#include <vkmorph/vkmorph.hpp>

int main() {
    std::vector<float> square = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    std::vector<float> diamond = {0, -1.4f, 0, 1.4f, 0, 0, 0, 1.4f, 0, -1.4f, 0, 0};
    std::vector<std::uint32_t> triangles = {0, 1, 2, 0, 2, 3};
    vkmorph::Engine engine;
    vkmorph::Morph morph({vkmorph::meshFromArrays(square, triangles), vkmorph::meshFromArrays(diamond, triangles)});
    vkmorph::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.camera.view = {0.0f, 0.0f};
    vkmorph::Renderer renderer(engine, morph, settings);
    vkmorph::RgbaImage frame = renderer.render(0.5f);
    std::size_t lit = 0;
    for (std::size_t i = 0; i < frame.pixels.size(); i += 4) lit += frame.pixels[i] > 100;
    std::printf("consumer: vkmorph %s (headers %d.%d.%d) drew %zu pixels on %s\n", vkmorph::version(),
                VKMORPH_VERSION_MAJOR, VKMORPH_VERSION_MINOR, VKMORPH_VERSION_PATCH, lit, engine.deviceName().c_str());
    return lit > 500 && engine.validationMessages() == 0 ? 0 : 1;
}

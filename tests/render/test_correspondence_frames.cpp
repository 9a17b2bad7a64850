// The t = 0 and t = 1 frames of a morph between different meshes against renders of the inputs themselves.
#include <catch2/catch.hpp>

#include "correspond/align.h"
#include "correspond/correspondence.h"
#include "mesh/obj_loader.h"
#include "render/morph_renderer.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;

TEST_CASE("the ends of spot -> bunny render like spot and the bunny themselves", "[gpu][render][correspond]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MeshData spot = loadObj(std::string(VKMORPH_MODELS_DIR) + "/spot.obj");
    MeshData bunny = loadObj(std::string(VKMORPH_MODELS_DIR) + "/stanford-bunny.obj");
    align(spot, bunny);
    MorphTopology morph = buildCorrespondence(spot, bunny);

    RenderSettings settings;
    settings.width = settings.height = 160;
    // One framing for all four renders, so that they can be compared pixel by pixel.
    vkmorph::Bounds both = merge(computeBounds(spot), computeBounds(bunny));
    settings.fitBounds = vkmorph::Box{vkmorph::fromGlm(both.min), vkmorph::fromGlm(both.max)};
    MorphRenderer morphing(context, morph.start, morph.end, settings);
    MorphRenderer spotItself(context, spot, spot, settings);
    MorphRenderer bunnyItself(context, bunny, bunny, settings);

    struct End {
        const char* name;
        RgbaImage frame, reference;
    };
    End ends[] = {{"t = 0 against spot", morphing.renderFrame(0.0f), spotItself.renderFrame(0.0f)},
                  {"t = 1 against the bunny", morphing.renderFrame(1.0f), bunnyItself.renderFrame(0.0f)}};
    for (const End& end : ends) {
        test::ImageDifference d = test::compareImages(end.frame, end.reference, 24);
        INFO(end.name << ": " << d.failingPixels << " of " << 160 * 160 << " pixels differ by more than 24 levels, "
                      << "largest difference " << d.maxChannelDifference);
        // At t = 1 spot's triangles, refined, lie within about 0.37 % of the diagonal of the bunny: where they
        // differ a little, a few pixels show it (shaded with the bunny's interpolated normals).
        CHECK(d.failingFraction < 0.01);
    }
    REQUIRE(validation.messages() == 0);
}

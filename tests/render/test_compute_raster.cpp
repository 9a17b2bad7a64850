#include <string>

#include <catch2/catch.hpp>

#include "support/modes.h"

#include <cstring>

#include "core/error.h"
#include "gpu/barriers.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/image.h"
#include "mesh/demo_shapes.h"
#include "render/compute_raster_pass.h"
#include "render/morph_renderer.h"
#include "render/visibility_pass.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

RgbaImage renderWith(gpu::Context& context, RenderSettings settings, RasterPath path, std::uint32_t divisions,
                    MorphRenderer::TriangleCounts* counts = nullptr) {
    settings.raster.path = path;
    MorphRenderer renderer(context, demoSphere(divisions), demoCube(divisions), settings);
    RgbaImage frame = renderer.renderFrame(0.5f);
    if (counts) *counts = renderer.surfaceTriangles(0);
    return frame;
}

// A small frame of `mode` with 3-pixel markers.
RenderSettings smallFrame(const char* mode) {
    RenderSettings settings;
    settings.width = 96;
    settings.height = 80;
    settings.modes = parseModes(mode);
    settings.vertexSize = 3.0f;
    return settings;
}

} // namespace

// The compute raster pass draws the pixels the graphics pipeline draws: a lost edge or marker, or a lost depth
// test (edges behind the surface showing through), changes many of them.
TEST_CASE("compute-rasterised edges and markers match the graphics pipeline's", "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    struct Case {
        const char* mode;
        VertexShape shape;
        float size;
    };
    const Case cases[] = {
        {"wire", VertexShape::Circle, 5.0f},         {"points", VertexShape::Circle, 5.0f},
        {"points", VertexShape::Square, 4.0f},       {"wire+points", VertexShape::Circle, 3.0f},
        {"surface+wire", VertexShape::Circle, 5.0f}, {"hidden-line", VertexShape::Circle, 5.0f},
        {"surface+wire+points", VertexShape::Square, 1.0f},
        // Without a surface the edges leave the columns inside their ends' round markers to them: a column cut
        // too far loses edge pixels between the markers (large markers leave the longest stretches).
        {"wire+points", VertexShape::Circle, 5.0f},   {"wire+points", VertexShape::Circle, 11.0f},
        {"wire+points", VertexShape::Square, 5.0f},
    };
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        // Sparse (150 vertices: a lost edge or marker shows), and dense (3,700 vertices, about one per two pixels)
        // in the modes that combine edges, markers and the surface's depth.
        for (std::uint32_t divisions : {4u, 24u}) {
            for (const Case& c : cases) {
                std::string mode = c.mode;
                if (divisions > 4 && mode != "wire+points" && mode != "surface+wire+points" && mode != "hidden-line")
                    continue;
                RenderSettings settings;
                settings.width = 96;
                settings.height = 80;
                settings.modes = parseModes(mode);
                settings.vertexShape = c.shape;
                settings.vertexSize = c.size;
                settings.camera.projection = projection;
                RgbaImage graphics = renderWith(context, settings, RasterPath::Graphics, divisions);
                RgbaImage compute = renderWith(context, settings, RasterPath::Compute, divisions);
                test::ImageDifference d = test::compareImages(compute, graphics, 0);
                const std::uint8_t background[3] = {31, 33, 41};
                std::size_t drawn = test::pixelsDifferentFrom(graphics, background, 0);
                INFO(c.mode << " " << divisions << " divisions, "
                            << (projection == Projection::Perspective ? "perspective" : "orthographic") << ": "
                            << d.failingPixels << " of " << drawn << " drawn pixels differ");
                CHECK(drawn > 300);
                CHECK(d.failingPixels <= 2 + drawn / 1000);
            }
        }
    }
    REQUIRE(validation.messages() == 0);
}

// The near plane cuts edges and markers in the compute pass as it cuts the graphics pipeline's: a camera inside
// the model sees the edges that cross the plane from their cut on.
TEST_CASE("compute-rasterised edges are clipped at the near plane as lines are", "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    RenderSettings settings = smallFrame("wire+points");
    settings.camera.projection = Projection::Perspective;
    settings.camera.eye = Vec3{0.2f, 0.1f, 0.3f}; // inside the demo's bounds
    RgbaImage graphics = renderWith(context, settings, RasterPath::Graphics, 12);
    RgbaImage compute = renderWith(context, settings, RasterPath::Compute, 12);
    test::ImageDifference d = test::compareImages(compute, graphics, 0);
    const std::uint8_t background[3] = {31, 33, 41};
    std::size_t drawn = test::pixelsDifferentFrom(graphics, background, 0);
    INFO(d.failingPixels << " of " << drawn << " drawn pixels differ");
    CHECK(drawn > 300);
    CHECK(d.failingPixels <= 2 + drawn / 1000);
    REQUIRE(validation.messages() == 0);
}

// The compute pass writes the target's own colour image directly (or, with nothing else drawn, the readback
// buffer itself); an application's image, which need not be a storage image, through its coverage buffer and a
// resolve draw: all give the same bytes, background included.
TEST_CASE("compute-rasterised edges and markers draw into an application's colour image as into the target's",
          "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    for (const char* mode : {"surface+wire+points", "wire+points", "points"}) {
        INFO(mode);
        RenderSettings settings = smallFrame(mode);
        settings.raster.path = RasterPath::Compute;
        settings.background = Color{0.2f, 0.5f, 0.7f, 0.6f};
        MorphRenderer renderer(context, demoSphere(12), demoCube(12), settings);
        RgbaImage own = renderer.renderFrame(0.5f);

        gpu::Image image(context, settings.width, settings.height, VK_FORMAT_R8G8B8A8_UNORM,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT);
        VkDeviceSize bytes = VkDeviceSize(settings.width) * settings.height * 4;
        gpu::Buffer readback(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
        context.submitOnce([&](VkCommandBuffer cmd) {
            renderer.recordFrame(cmd, 0, 0.5f, {.image = image.handle(), .view = image.view(),
                                                .layout = VK_IMAGE_LAYOUT_UNDEFINED});
            gpu::imageBarrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                     .imageExtent = {settings.width, settings.height, 1}};
            vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1,
                                   &region);
            gpu::bufferBarrier(cmd, readback.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        readback.invalidate();
        RgbaImage external{.width = settings.width,
                           .height = settings.height,
                           .pixels = std::vector<std::uint8_t>(bytes)};
        std::memcpy(external.pixels.data(), readback.mapped(), bytes);
        // And the target's own again after the external frame (its colour image was only bound meanwhile).
        RgbaImage ownAgain = renderer.renderFrame(0.5f);
        const std::uint8_t background[3] = {51, 128, 179};
        CHECK(test::pixelsDifferentFrom(own, background, 0) > 500);
        CHECK(test::compareImages(external, own, 0).failingPixels == 0);
        CHECK(test::compareImages(ownAgain, own, 0).failingPixels == 0);
        CHECK(own.pixels[3] == 153); // the background's alpha, where nothing is drawn (a corner)
        CHECK(external.pixels[3] == 153);
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("the raster path refuses a value outside its enumeration", "[render][crast]") {
    RenderSettings settings;
    settings.raster.path = RasterPath(7);
    try {
        checkRenderSettings(settings);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.setting() == "raster.path");
    }
}

TEST_CASE("auto leaves sparse overlays to the graphics pipeline and draws dense ones in compute",
          "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    RenderSettings s; // 512 x 512
    s.modes = parseModes("wire+points");
    // 0.004 and 1.1 primitives per pixel: below and above the rule on any device.
    ComputeRasterChoice sparse = chooseComputeRaster(context, s, 700, 300);
    ComputeRasterChoice dense = chooseComputeRaster(context, s, 200'000, 100'000);
    CHECK_FALSE(sparse.any());
    CHECK((dense.edges && dense.points));
    s.raster.path = RasterPath::Compute;
    CHECK(chooseComputeRaster(context, s, 700, 300).edges);
    s.raster.path = RasterPath::Graphics;
    CHECK_FALSE(chooseComputeRaster(context, s, 200'000, 100'000).any());
    // What the compute pass does not match stays on the graphics pipeline.
    s.raster.path = RasterPath::Compute;
    RenderSettings dotted = s;
    dotted.edgeStyle = EdgeStyle::Dotted;
    ComputeRasterChoice d = chooseComputeRaster(context, dotted, 700, 300);
    CHECK((!d.edges && d.points));
    RenderSettings large = s;
    large.vertexSize = 20.0f; // markers over 16 px stay quads, and the edges under them too
    CHECK_FALSE(chooseComputeRaster(context, large, 700, 300).any());
    RenderSettings msaa = s;
    msaa.samples = 4;
    CHECK_FALSE(chooseComputeRaster(context, msaa, 700, 300).any());
}

// The surface's small triangles in compute (a visibility buffer) give the pixels the graphics pipeline gives, in
// colour (within two levels: the resolve interpolates the same per-vertex lighting its own way) and depth: a lost
// triangle shows the background or what is behind it, a lost depth test the back faces (drawn here, so that
// triangles of both paths have to hide each other), a resolve that writes no depth the edges behind the surface.
TEST_CASE("the surface's small triangles in compute match the graphics pipeline's", "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    if (!context.bufferInt64Atomics()) {
        WARN("the device has no 64-bit buffer atomics: the graphics pipeline draws every surface");
        return;
    }
    test::ValidationScope validation(context);
    struct Case {
        const char* mode;
        bool backFaces; // culled
        bool lineEdges; // false: edges as quads, drawn by the graphics pipeline after the resolve
    };
    const Case cases[] = {{"surface", true, true},
                          {"surface", false, true},
                          {"surface+wire", false, true},
                          {"surface+wire", true, false},
                          {"hidden-line", true, true}};
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        // Sparse (218 vertices, triangles of about 10 pixels: both paths draw some), and dense (9,602 vertices,
        // 2.5 triangles a pixel: nearly all in compute).
        for (std::uint32_t divisions : {6u, 40u}) {
            for (const Case& c : cases) {
                RenderSettings settings;
                settings.width = 96;
                settings.height = 80;
                settings.modes = parseModes(c.mode);
                settings.raster.backFaceCulling = c.backFaces;
                settings.raster.lineEdges = c.lineEdges;
                settings.camera.projection = projection;
                MorphRenderer::TriangleCounts drawnBy;
                RgbaImage graphics = renderWith(context, settings, RasterPath::Graphics, divisions);
                RgbaImage compute = renderWith(context, settings, RasterPath::Compute, divisions, &drawnBy);
                test::ImageDifference d = test::compareImages(compute, graphics, 2);
                const std::uint8_t background[3] = {31, 33, 41};
                std::size_t drawn = test::pixelsDifferentFrom(graphics, background, 0);
                INFO(c.mode << (c.backFaces ? "" : ", back faces drawn") << (c.lineEdges ? "" : ", quad edges")
                            << ", " << divisions << " divisions, "
                            << (projection == Projection::Perspective ? "perspective" : "orthographic") << ": "
                            << d.failingPixels << " of " << drawn << " drawn pixels differ; the graphics pipeline drew "
                            << drawnBy.kept << " of " << drawnBy.triangles << " triangles");
                CHECK(drawn > 500);
                CHECK(d.failingPixels <= 2 + drawn / 1000);
                // The compute path was taken: the graphics pipeline drew only some of the triangles (the dense
                // mesh: hardly any).
                CHECK(drawnBy.culled);
                CHECK(drawnBy.kept < (divisions > 6 ? drawnBy.triangles / 20 : drawnBy.triangles));
            }
        }
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("auto draws the surface's small triangles in compute only where they are dense, on a CPU device",
          "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    RenderSettings s; // 512 x 512
    bool cpu = context.info().type == "cpu" && context.bufferInt64Atomics();
    // 0.004 and 2 triangles per pixel.
    CHECK_FALSE(chooseComputeSurface(context, s, 600, 1'000));
    CHECK(chooseComputeSurface(context, s, 260'000, 520'000) == cpu);
    s.raster.path = RasterPath::Compute;
    CHECK(chooseComputeSurface(context, s, 600, 1'000) == context.bufferInt64Atomics());
    // What the resolve does not reproduce stays on the graphics pipeline.
    RenderSettings phong = s;
    phong.shading = Shading::Phong;
    CHECK_FALSE(chooseComputeSurface(context, phong, 600, 1'000));
    phong.modes = parseModes("hidden-line"); // its surface has no colour
    CHECK(chooseComputeSurface(context, phong, 600, 1'000) == context.bufferInt64Atomics());
    RenderSettings msaa = s;
    msaa.samples = 4;
    CHECK_FALSE(chooseComputeSurface(context, msaa, 600, 1'000));
    RenderSettings noCull = s;
    noCull.raster.computeCull = Switch::Off;
    CHECK_FALSE(chooseComputeSurface(context, noCull, 600, 1'000));
    s.raster.path = RasterPath::Graphics;
    CHECK_FALSE(chooseComputeSurface(context, s, 260'000, 520'000));
}

// Measurable properties of the render styles, rather than eyeballing alone.
#include <catch2/catch.hpp>

#include "support/modes.h"

#include <algorithm>
#include <set>
#include <utility>

#include "mesh/demo_shapes.h"
#include "render/morph_renderer.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

// A square outline (four edges, two triangles) in the z = 0 plane, seen head on.
MeshData square(float half) {
    MeshData m;
    m.source = "square";
    m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.triangles = {0, 1, 2, 0, 2, 3};
    m.edges = {{0, 1}, {0, 3}, {1, 2}, {2, 3}};
    return m;
}

RenderSettings headOn(std::uint32_t size) {
    RenderSettings s;
    s.width = s.height = size;
    s.camera.view = {.yawDegrees = 0.0f, .pitchDegrees = 0.0f};
    s.background = {0.0f, 0.0f, 0.0f, 1.0f};
    return s;
}

RgbaImage render(const MeshData& mesh, const RenderSettings& settings) {
    gpu::Context& context = test::validatedContext();
    MorphRenderer renderer(context, mesh, mesh, settings);
    return renderer.renderFrame(0.0f);
}

std::size_t lit(const RgbaImage& image) {
    const std::uint8_t black[3] = {0, 0, 0};
    return test::pixelsDifferentFrom(image, black, 0);
}

} // namespace

TEST_CASE("dotted edges light about half the pixels of solid ones", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(128);
    s.modes = parseModes("wire");
    s.edgeWidth = 2.0f;
    std::size_t solid = lit(render(square(0.5f), s));
    s.edgeStyle = EdgeStyle::Dotted;
    std::size_t dotted = lit(render(square(0.5f), s));
    INFO("solid " << solid << ", dotted " << dotted);
    CHECK(solid > 200);
    CHECK(double(dotted) / double(solid) == Approx(0.5).margin(0.12));
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("edge width scales the lit pixels", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(128);
    s.modes = parseModes("wire");
    s.edgeWidth = 1.0f;
    std::size_t one = lit(render(square(0.5f), s));
    s.edgeWidth = 4.0f;
    std::size_t four = lit(render(square(0.5f), s));
    INFO("width 1: " << one << ", width 4: " << four);
    CHECK(double(four) / double(one) == Approx(4.0).margin(0.6));
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("round vertex markers are round and square ones are square", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    MeshData point;
    point.source = "one point";
    point.positions = {{0, 0, 0}, {1, 1, 0}, {-1, -1, 0}}; // the outer two only set the bounds
    point.normals.assign(3, glm::vec3(0, 0, 1));
    point.points = {0};
    RenderSettings s = headOn(64);
    s.modes = parseModes("points");
    s.vertexSize = 30.0f;
    s.vertexColor = {1, 1, 1, 1};
    for (VertexShape shape : {VertexShape::Circle, VertexShape::Square}) {
        s.vertexShape = shape;
        RgbaImage image = render(point, s);
        bool round = shape == VertexShape::Circle;
        INFO((round ? "circle" : "square"));
        CHECK(image.pixel(32, 32)[0] == 255);      // centre
        CHECK(image.pixel(32 + 12, 32)[0] == 255); // on the axis, inside both shapes
        // Near a corner of the 30 px box: outside the circle (distance 17 > 15), inside the square.
        CHECK(image.pixel(32 + 12, 32 + 12)[0] == (round ? 0 : 255));
        CHECK(image.pixel(32 - 13, 32 - 13)[0] == (round ? 0 : 255));
        std::size_t area = lit(image);
        CHECK(double(area) == Approx(round ? 3.14159 * 15 * 15 : 30.0 * 30.0).epsilon(0.08));
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("hidden-line hides the edges behind the surface", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s;
    s.width = s.height = 128;
    s.background = {0, 0, 0, 1};
    s.edgeColor = vkmorph::Color{1, 1, 1, 1};
    MeshData sphere = demoSphere(6);
    s.modes = parseModes("wire");
    RgbaImage wire = render(sphere, s);
    s.modes = parseModes("hidden-line");
    RgbaImage hidden = render(sphere, s);
    std::size_t onlyInWire = 0, onlyInHidden = 0;
    for (std::size_t i = 0; i < wire.pixels.size(); i += 4) {
        bool w = wire.pixels[i] > 0, h = hidden.pixels[i] > 0;
        onlyInWire += w && !h;
        onlyInHidden += h && !w;
    }
    INFO("wire " << lit(wire) << ", hidden-line " << lit(hidden));
    CHECK(lit(hidden) < lit(wire) * 3 / 4); // about half the sphere's edges face away
    CHECK(onlyInWire > 300);
    CHECK(onlyInHidden == 0);              // every edge hidden-line shows, wire shows too
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("MSAA gives intermediate values along edges", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(64);
    s.baseColor = vkmorph::Color{1, 1, 1, 1};
    s.light.ambient = 1.0f; // a flat white surface: only coverage can make grey pixels
    s.light.intensity = 0.0f;
    s.scene.rotateDegrees = {0.0f, 0.0f, 20.0f}; // slanted edges
    auto greys = [](const RgbaImage& image) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < image.pixels.size(); i += 4) n += image.pixels[i] > 0 && image.pixels[i] < 255;
        return n;
    };
    RgbaImage aliased = render(square(0.5f), s);
    s.samples = 4; // every Vulkan device supports 4 samples for colour and depth
    RgbaImage smooth = render(square(0.5f), s);
    CHECK(greys(aliased) == 0);
    CHECK(greys(smooth) > 40);
    CHECK(lit(smooth) == Approx(double(lit(aliased))).epsilon(0.1));

    s.samples = 3;
    CHECK_THROWS_WITH(render(square(0.5f), s), Catch::Contains("samples: 3 samples per pixel") && Catch::Contains("supports"));
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("a transparent background has alpha 0 and the surface alpha 255", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(32);
    s.background = vkmorph::Color{0, 0, 0, 0};
    RgbaImage image = render(square(0.5f), s);
    CHECK(image.pixel(0, 0)[3] == 0);
    CHECK(image.pixel(16, 16)[3] == 255);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("per-vertex colours are used when the mesh has them, and can be turned off", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    MeshData m = square(0.5f);
    m.colors.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
    RenderSettings s = headOn(32);
    s.baseColor = {1.0f, 0.0f, 0.0f};
    RgbaImage colored = render(m, s);
    CHECK(colored.pixel(16, 16)[0] == 0);
    CHECK(colored.pixel(16, 16)[1] > 100);
    s.vertexColors = false;
    RgbaImage plain = render(m, s);
    CHECK(plain.pixel(16, 16)[0] > 100);
    CHECK(plain.pixel(16, 16)[1] == 0);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("flat, Gouraud and Phong shading differ on a coarse sphere, and flat is constant per face", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s;
    s.width = s.height = 96;
    MeshData sphere = demoSphere(3);
    std::vector<RgbaImage> images;
    for (Shading shading : {Shading::Gouraud, Shading::Flat, Shading::Phong}) {
        s.shading = shading;
        images.push_back(render(sphere, s));
    }
    CHECK(images[0].pixels != images[1].pixels);
    CHECK(images[0].pixels != images[2].pixels);
    CHECK(images[1].pixels != images[2].pixels);
    // Few distinct shades when each face has one, many when they vary across faces.
    auto shades = [](const RgbaImage& image) {
        std::set<std::uint32_t> distinct;
        for (std::size_t i = 0; i < image.pixels.size(); i += 4)
            distinct.insert(image.pixels[i] << 16 | image.pixels[i + 1] << 8 | image.pixels[i + 2]);
        return distinct.size();
    };
    INFO("shades: gouraud " << shades(images[0]) << ", flat " << shades(images[1]) << ", phong " << shades(images[2]));
    CHECK(shades(images[1]) < 80); // 3x3 quads per cube face: 108 triangles, about half of them visible
    CHECK(shades(images[0]) > 3 * shades(images[1]));
    CHECK(shades(images[2]) > 3 * shades(images[1]));
    REQUIRE(validation.messages() == 0);
}

// An open mesh shows its back faces (the inside of a bowl, faces wound the other way): they are lit from their own
// side, as OpenGL's two-sided lighting does, so the same bowl with every triangle wound the other way and every
// normal reversed looks the same, in every shading and on both raster paths (the compute path rasterises the
// small triangles itself). Lit one-sided, the faces seen from behind would be dark. Wound the other way with its
// normals kept (as a file wound inside out may come) it looks the same too: its normals point to its faces' back
// sides. Mirrored by a scene transform, it looks as the bowl mirrored by hand.
TEST_CASE("back faces of an open mesh are lit from their own side", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    MeshData bowl = demoSphere(16);
    std::vector<std::uint32_t> lower;
    for (std::size_t i = 0; i < bowl.triangles.size(); i += 3) {
        float top = std::max({bowl.positions[bowl.triangles[i]].y, bowl.positions[bowl.triangles[i + 1]].y,
                              bowl.positions[bowl.triangles[i + 2]].y});
        if (top < 0.3f) lower.insert(lower.end(), bowl.triangles.begin() + std::ptrdiff_t(i),
                                     bowl.triangles.begin() + std::ptrdiff_t(i + 3));
    }
    bowl.triangles = lower;
    bowl.edges.clear();
    bowl.closed.reset();
    MeshData reversed = bowl;
    for (std::size_t i = 0; i < reversed.triangles.size(); i += 3)
        std::swap(reversed.triangles[i + 1], reversed.triangles[i + 2]);
    for (glm::vec3& n : reversed.normals) n = -n;
    MeshData insideOut = reversed;
    insideOut.normals = bowl.normals;
    MeshData mirrored = reversed;
    for (glm::vec3& p : mirrored.positions) p.x = -p.x;
    for (glm::vec3& n : mirrored.normals) n = glm::vec3(n.x, -n.y, -n.z); // mirrored, and the reversal undone
    RenderSettings s;
    s.width = s.height = 96;
    s.camera.view = {.yawDegrees = 30.0f, .pitchDegrees = 50.0f}; // from above: the inside shows
    for (RasterPath path : {RasterPath::Graphics, RasterPath::Compute}) {
        for (Shading shading : {Shading::Gouraud, Shading::Flat, Shading::Phong}) {
            if (path == RasterPath::Compute && shading != Shading::Gouraud) continue; // compute: Gouraud only
            INFO((path == RasterPath::Compute ? "compute" : "graphics") << " path, shading " << int(shading));
            s.raster.path = path;
            s.shading = shading;
            RgbaImage a = render(bowl, s), b = render(reversed, s);
            const std::uint8_t background[3] = {31, 33, 41};
            CHECK(test::pixelsDifferentFrom(a, background, 0) > 2000);
            test::ImageDifference d = test::compareImages(b, a, 1);
            INFO(d.failingPixels << " pixels differ by more than a level, at most " << d.maxChannelDifference);
            CHECK(d.failingPixels <= 10);
            test::ImageDifference w = test::compareImages(render(insideOut, s), a, 1);
            INFO("wound inside out: " << w.failingPixels << " pixels differ by more than a level, at most "
                                      << w.maxChannelDifference);
            CHECK(w.failingPixels <= 10);
            RenderSettings mirroring = s;
            mirroring.scene.scale = Vec3{-1.0f, 1.0f, 1.0f};
            test::ImageDifference m = test::compareImages(render(bowl, mirroring), render(mirrored, s), 1);
            INFO("mirrored: " << m.failingPixels << " pixels differ by more than a level, at most "
                              << m.maxChannelDifference);
            CHECK(m.failingPixels <= 10);
        }
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("scene transforms move the model within the fitted view", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(64);
    auto centroidX = [](const RgbaImage& image) {
        double sum = 0, n = 0;
        for (std::uint32_t y = 0; y < image.height; ++y)
            for (std::uint32_t x = 0; x < image.width; ++x)
                if (image.pixel(x, y)[0] > 0) {
                    sum += x;
                    n += 1;
                }
        return sum / n;
    };
    double before = centroidX(render(square(0.25f), s));
    s.scene.translate = {0.2f, 0.0f, 0.0f};
    double after = centroidX(render(square(0.25f), s));
    CHECK(before == Approx(31.5).margin(0.6));
    CHECK(after > before + 5.0);
    s.scene.translate = {0.0f, 0.0f, 0.0f};
    s.models.resize(2);
    s.models[0].scale = {2.0f, 2.0f, 2.0f};
    std::size_t scaled = lit(render(square(0.25f), s));
    s.models[0].scale = {1.0f, 1.0f, 1.0f};
    // The camera is fitted to the scaled model, so its size in the frame stays; the scene scale is not refitted.
    s.scene.scale = {0.5f, 0.5f, 0.5f};
    std::size_t shrunk = lit(render(square(0.25f), s));
    s.scene.scale = {1.0f, 1.0f, 1.0f};
    std::size_t plain = lit(render(square(0.25f), s));
    CHECK(double(scaled) == Approx(double(plain)).epsilon(0.05));
    CHECK(double(shrunk) == Approx(double(plain) / 4).epsilon(0.1));
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("perspective differs from orthographic, and an orbit turns the camera over the sequence", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    gpu::Context& context = test::validatedContext();
    RenderSettings s;
    s.width = s.height = 64;
    MeshData cube = demoCube(2);
    RgbaImage ortho = render(cube, s);
    s.camera.projection = Projection::Perspective;
    RgbaImage perspective = render(cube, s);
    CHECK(ortho.pixels != perspective.pixels);
    CHECK(lit(perspective) > 64 * 64 / 10);

    s.camera.projection = Projection::Orthographic;
    s.camera.orbitDegrees = 360.0f;
    MorphRenderer renderer(context, cube, cube, s);
    RgbaImage start = renderer.renderFrame(0.0f, 0.0f);
    RgbaImage quarter = renderer.renderFrame(0.0f, 0.25f);
    RgbaImage full = renderer.renderFrame(0.0f, 1.0f);
    CHECK(start.pixels != quarter.pixels);
    CHECK(test::compareImages(start, full, 2).failingPixels <= 4); // a whole turn comes back
    REQUIRE(validation.messages() == 0);
}

namespace {

// The box around the pixels that are not black.
struct PixelBox {
    int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1;
    int width() const { return maxX - minX + 1; }
    int height() const { return maxY - minY + 1; }
    bool inside(const RgbaImage& image, int border) const {
        return minX >= border && minY >= border && maxX < int(image.width) - border &&
               maxY < int(image.height) - border;
    }
};

// A closed box, outward-facing triangles: its silhouette is the hull of its bounds' projected corners.
MeshData boxMesh(glm::vec3 half) {
    MeshData m;
    m.source = "box";
    for (int i = 0; i < 8; ++i)
        m.positions.push_back({i & 1 ? half.x : -half.x, i & 2 ? half.y : -half.y, i & 4 ? half.z : -half.z});
    m.triangles = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                   2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    m.normals = computeNormals(m.positions, m.triangles);
    return m;
}

PixelBox litBox(const RgbaImage& image) {
    PixelBox box;
    for (std::uint32_t y = 0; y < image.height; ++y)
        for (std::uint32_t x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
            box.minX = std::min(box.minX, int(x));
            box.maxX = std::max(box.maxX, int(x));
            box.minY = std::min(box.minY, int(y));
            box.maxY = std::max(box.maxY, int(y));
        }
    return box;
}

} // namespace

TEST_CASE("the fitted camera fills the frame with the model, up to a small margin", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    gpu::Context& context = test::validatedContext();
    // Head on, a square's box is the square: it spans the frame but for the margin (1/1.05 of 64 pixels).
    RgbaImage headOnFrame = render(square(0.25f), headOn(64));
    PixelBox flat = litBox(headOnFrame);
    CHECK(flat.width() >= 58);
    CHECK(flat.height() >= 58);
    CHECK(flat.inside(headOnFrame, 1));

    // From the default view, orthographic and perspective: the cube's projection reaches within a few pixels of
    // two opposite sides of the frame and touches none.
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        RenderSettings s;
        s.width = s.height = 64;
        s.background = {0.0f, 0.0f, 0.0f, 1.0f};
        s.light.ambient = 0.3f;
        s.camera.projection = projection;
        RgbaImage frame = render(boxMesh({0.5f, 0.5f, 0.5f}), s);
        PixelBox box = litBox(frame);
        INFO("projection " << int(projection) << ": " << box.width() << " x " << box.height());
        CHECK(box.inside(frame, 1));
        CHECK(std::max(box.width(), box.height()) >= 56);

        // A long bar turned by the scene's rotation is still held whole, and still fills the frame.
        s.scene.rotateDegrees = {0.0f, 0.0f, 60.0f};
        frame = render(boxMesh({2.0f, 0.5f, 0.5f}), s);
        box = litBox(frame);
        CHECK(box.inside(frame, 1));
        CHECK(std::max(box.width(), box.height()) >= 56);
    }

    // A turntable: one fit for the whole turn, every frame held, and the model as large as the turn allows.
    RenderSettings s;
    s.width = s.height = 64;
    s.background = {0.0f, 0.0f, 0.0f, 1.0f};
    s.light.ambient = 0.3f;
    s.camera.orbitDegrees = 360.0f;
    MeshData bar = boxMesh({0.5f, 0.5f, 1.5f});
    MorphRenderer renderer(context, bar, bar, s);
    int widest = 0;
    for (int i = 0; i < 8; ++i) {
        RgbaImage frame = renderer.renderFrame(0.0f, float(i) / 8.0f);
        PixelBox box = litBox(frame);
        INFO("orbit frame " << i);
        CHECK(box.inside(frame, 1));
        widest = std::max(widest, box.width());
    }
    CHECK(widest >= 48);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("settings the mesh cannot honour are clear errors", "[gpu][render][styles]") {
    MeshData cloud;
    cloud.source = "cloud.obj";
    cloud.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    cloud.normals.assign(3, glm::vec3(0, 0, 1));
    RenderSettings s;
    s.width = s.height = 16;
    CHECK_THROWS_WITH(render(cloud, s), Catch::Contains("cloud.obj") && Catch::Contains("no faces"));
    s.modes = parseModes("wire");
    CHECK_THROWS_WITH(render(cloud, s), Catch::Contains("no edges"));
    s.modes = parseModes("points");
    CHECK(lit(render(cloud, s)) > 0);
    CHECK_THROWS_WITH(parseModes("surface+wires"), Catch::Contains("wires"));
}

TEST_CASE("the light's position, colour and intensity and the ambient term shade as set", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(32);
    s.baseColor = vkmorph::Color{1, 1, 1, 1};
    s.light.position = vkmorph::Vec3{0.0f, 0.0f, 5.0f}; // straight in front of the square: N.L = 1 at the centre
    s.light.color = {1.0f, 0.0f, 0.0f};
    s.light.intensity = 0.5f;
    s.light.ambient = 0.25f;
    RgbaImage frontLit = render(square(0.5f), s);
    const std::uint8_t* front = frontLit.pixel(16, 16);
    CHECK(int(front[0]) == Approx(0.75 * 255).margin(3)); // ambient + red diffuse
    CHECK(int(front[1]) == Approx(0.25 * 255).margin(2)); // ambient only
    s.light.position = vkmorph::Vec3{0.0f, 0.0f, -5.0f};      // behind the square: ambient only
    RgbaImage backLit = render(square(0.5f), s);
    const std::uint8_t* behind = backLit.pixel(16, 16);
    CHECK(int(behind[0]) == Approx(0.25 * 255).margin(2));
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("an explicit camera position and the field of view frame the model as asked", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    RenderSettings s = headOn(64);
    s.camera.eye = vkmorph::Vec3{0.0f, 0.0f, 10.0f}; // head on, like the default view
    RgbaImage fromEye = render(square(0.5f), s);
    s.camera.eye.reset();
    RgbaImage fitted = render(square(0.5f), s);
    CHECK(test::compareImages(fromEye, fitted, 2).failingPixels == 0); // orthographic: the distance does not matter

    s.camera.projection = Projection::Perspective;
    s.camera.fovDegrees = 40.0f;
    std::size_t wide = lit(render(square(0.5f), s));
    s.camera.eye = vkmorph::Vec3{0.0f, 0.0f, 6.0f}; // farther than the fitted distance: smaller
    std::size_t far = lit(render(square(0.5f), s));
    CHECK(far < wide * 3 / 4);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("per-mesh translate and rotate apply to one end of the morph only", "[gpu][render][styles]") {
    test::ValidationScope validation(test::validatedContext());
    gpu::Context& context = test::validatedContext();
    RenderSettings s = headOn(64);
    s.models.resize(2);
    s.models[1].translate = {1.0f, 0.0f, 0.0f};
    s.models[1].rotateDegrees = {0.0f, 0.0f, 45.0f};
    MeshData m = square(0.25f);
    MorphRenderer renderer(context, m, m, s);
    RgbaImage start = renderer.renderFrame(0.0f), end = renderer.renderFrame(1.0f);
    auto litInColumns = [](const RgbaImage& image, std::uint32_t from, std::uint32_t to) {
        std::size_t n = 0;
        for (std::uint32_t y = 0; y < image.height; ++y)
            for (std::uint32_t x = from; x < to; ++x) n += image.pixel(x, y)[0] > 0;
        return n;
    };
    // The camera frames both ends: the start on the left, the end (moved +x) on the right.
    CHECK(litInColumns(start, 0, 32) > 10 * litInColumns(start, 32, 64));
    CHECK(litInColumns(end, 32, 64) > 10 * litInColumns(end, 0, 32));
    // Rotated 45 degrees the end square is a diamond: its top row is a tip, where the unrotated start's is a side.
    auto topRowWidth = [](const RgbaImage& image) {
        for (std::uint32_t y = 0; y < image.height; ++y) {
            std::size_t n = 0;
            for (std::uint32_t x = 0; x < image.width; ++x) n += image.pixel(x, y)[0] > 0;
            if (n > 0) return n;
        }
        return std::size_t(0);
    };
    CHECK(topRowWidth(start) >= 8);
    CHECK(topRowWidth(end) <= 4);
    CHECK(lit(end) == Approx(double(lit(start))).epsilon(0.15));
    REQUIRE(validation.messages() == 0);
}

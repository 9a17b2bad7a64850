#include <catch2/catch.hpp>
#include <iostream>
#include "correspond/align.h"
#include "correspond/correspondence.h"
#include "correspond/fidelity.h"
#include "correspond/mesh_stats.h"
#include "mesh/obj_loader.h"
using namespace vkmorph;
TEST_CASE("scratch", "[.scratch]") {
    const char* names[] = {"cow","fandisk","homer","spot","stanford-bunny","suzanne","teapot"};
    for (auto n : names) {
        Mesh m = loadObj(std::string(VKMORPH_MODELS_DIR) + "/" + n + ".obj");
        auto s = analyse(m);
        std::cout << n << " V" << s.vertices << " loose" << s.looseVertices << " F" << s.triangles << " E" << s.edges << " C" << s.components
                  << " bnd" << s.boundaryEdges << " nm" << s.nonManifoldEdges << " flip" << s.flippedEdges << " deg" << s.degenerateFaces
                  << " chi" << s.eulerCharacteristic << " genus" << (s.genus ? std::to_string(*s.genus) : "-") << " diag " << computeBounds(m).diagonal() << "\n";
    }
    const char* env = std::getenv("PAIR");
    std::string pa = env ? env : "spot", pb = std::getenv("PAIRB") ? std::getenv("PAIRB") : "stanford-bunny";
    Mesh a = loadObj(std::string(VKMORPH_MODELS_DIR) + "/" + pa + ".obj"), b = loadObj(std::string(VKMORPH_MODELS_DIR) + "/" + pb + ".obj");
    align(a, b);
    for (auto method : {CorrespondenceMethod::Project, CorrespondenceMethod::TwoWay}) {
        auto topo = buildCorrespondence(a, b, method);
        std::cout << topo.method << " " << topo.seconds * 1000 << " ms\n";
        auto t0 = std::chrono::steady_clock::now();
        auto f = measureFidelity(topo, a, b);
        std::cout << "fidelity " << f.start * 100 << "% " << f.end * 100 << "% in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    }
}

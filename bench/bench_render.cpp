// Offscreen render time (core/render) on the largest shared mesh.
//
// Usage: bench_render [PATH] [RUNS]
//   PATH defaults to ../shared/data/meshes/derived_ogre_subdiv1.obj (496k faces), RUNS to 5.
// Parses the mesh once, then times render() at 1024x768 (iso view, edges on, the
// default 2x supersampling) RUNS times and prints the median; also the median for
// one and for two panels of the 12-face cube (the fixed cost of a context and a frame)
// and for encode_png of the result.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "core/render/Renderer.h"

namespace {

using namespace mvcs::core;

mvcs::core::Mesh load(const std::string& path) {
  std::string bytes = bench::read_all(path);
  return read_mesh(bytes, *format_from_path(path), path);
}

template <class F>
double median_seconds(int runs, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(bench::seconds_since(t0));
  }
  return bench::median(t);
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : MVCS_SHARED_DIR "/data/meshes/derived_ogre_subdiv1.obj";
  int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  Mesh big = load(path);
  Mesh cube = load(MVCS_SHARED_DIR "/data/meshes/igl_cube.off");
  render::RenderOptions o;  // 1024x768, iso, edges, supersample 2
  std::printf("bench_render: %s, %zu faces, %zu vertices, %dx%d, %d runs, load %s\n", path.c_str(),
              big.face_count(), big.vertex_count(), o.width, o.height, runs, bench::load_average().c_str());

  render::Panel p;
  p.mesh = &big;
  p.caption = "large";
  render::Image image;
  double t_big = median_seconds(runs, [&] { image = render::render({p}, {}, o); });
  render::RenderOptions o1 = o;
  o1.supersample = 1;
  double t_big_ss1 = median_seconds(runs, [&] { render::render({p}, {}, o1); });
  // Per-face colours on two panels of the large mesh: what a diff render costs.
  render::Panel a = p, b = p;
  a.face_colors.assign(big.face_count(), render::kDeleted);
  b.vertex_colors.assign(big.vertex_count(), render::kMoved);
  double t_two = median_seconds(runs, [&] { render::render({a, b}, {{render::kDeleted, "deleted"}}, o); });
  render::Panel c;
  c.mesh = &cube;
  c.caption = "cube";
  double t_cube = median_seconds(runs, [&] { render::render({c}, {}, o); });
  double t_cube_ss1 = median_seconds(runs, [&] { render::render({c}, {}, o1); });
  double t_png = median_seconds(runs, [&] { render::encode_png(image); });

  std::printf("render large mesh, 1 panel:                 %.3f s (median)\n", t_big);
  std::printf("render large mesh, 1 panel, no supersample: %.3f s (median)\n", t_big_ss1);
  std::printf("render large mesh, 2 panels, colours:       %.3f s (median)\n", t_two);
  std::printf("render cube (fixed cost):                   %.3f s (median)\n", t_cube);
  std::printf("render cube, no supersample:                %.3f s (median)\n", t_cube_ss1);
  std::printf("encode_png 1024x768:                        %.3f s (median)\n", t_png);
  return 0;
}

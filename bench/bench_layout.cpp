// Layout extraction over every mesh file in the shared data: that each file comes back
// byte for byte, how many need a verbatim layout, the layout's size and the time spent.
//   bench_layout [DATA_DIR]     (default: the shared data)
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/MeshFile.h"

namespace fs = std::filesystem;
using namespace mvcs;

static std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

static size_t layout_bytes(const core::layout::FileLayout& l) {
  size_t n = l.items.size() * 6 + l.exceptions.size() * 6 + l.styles.size() * 3 + l.strips.size() * 2;
  for (const auto& s : l.literals) n += s.size();
  return n;
}

int main(int argc, char** argv) {
  fs::path root = argc > 1 ? fs::path(argv[1]) : fs::path(MVCS_SHARED_DIR) / "data";
  size_t files = 0, exact = 0, verbatim = 0, canonical = 0, bytes = 0, lbytes = 0;
  double extract_s = 0, write_s = 0;
  std::vector<fs::path> paths;
  for (auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && core::format_from_path(e.path().string())) paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    std::string data = slurp(p);
    core::Mesh m;
    try {
      m = core::read_mesh(data, *core::format_from_path(p.string()), p.string());
    } catch (const std::exception& e) {
      std::printf("unreadable %s: %s\n", p.c_str(), e.what());
      continue;
    }
    ++files;
    bytes += data.size();
    auto t0 = std::chrono::steady_clock::now();
    auto l = core::extract_layout(data, m);
    auto t1 = std::chrono::steady_clock::now();
    std::string back = core::write_mesh(m, l);
    auto t2 = std::chrono::steady_clock::now();
    extract_s += std::chrono::duration<double>(t1 - t0).count();
    write_s += std::chrono::duration<double>(t2 - t1).count();
    exact += back == data;
    verbatim += l.verbatim;
    canonical += l.empty();
    size_t lb = l.verbatim ? data.size() : layout_bytes(l);
    lbytes += lb;
    if (argc > 2 && p.string().find(argv[2]) != std::string::npos) {
      for (size_t i = 0; i < l.exceptions.size() && i < 6; ++i)
        std::printf("exception %u#%u: [%s]\n", l.exceptions[i].element, l.exceptions[i].index,
                    l.literals[l.exceptions[i].literal].c_str());
      for (const auto& st : l.styles) std::printf("style kind %d precision %d exp %d\n", int(st.kind), st.precision, st.exponent_digits);
    }
    if (l.verbatim || lb > 2000)
      std::printf("%-9s %8zu B layout, %5zu exceptions  %s (%zu B)\n", l.verbatim ? "verbatim" : "layout", lb,
                  l.exceptions.size(), p.lexically_relative(root).c_str(), data.size());
  }
  std::printf("%zu files, %zu exact, %zu canonical, %zu verbatim; %zu B of files, %zu B of layouts (uncompressed)\n",
              files, exact, canonical, verbatim, bytes, lbytes);
  std::printf("extract %.3f s, write %.3f s\n", extract_s, write_s);
  return exact == files ? 0 : 1;
}

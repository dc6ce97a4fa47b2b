#include "vcs/repo/Repository.h"

#include "vcs/base/Error.h"
#include "vcs/store/LmdbBackend.h"
#include "vcs/store/MemoryBackend.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

namespace {

// A new store's one ref: HEAD on the unborn branch main.
void start_history(Backend& backend) {
  auto txn = backend.begin(true);
  Refs(*txn).set_symbolic(kHead, std::string(kBranchPrefix) + "main");
  txn->commit();
}

// Written last, after the store: a half-made repository without its config is not one.
Config write_new_config(const fs::path& dir, bool bare) {
  Config config = Config::load(dir / "config");
  config.set("core.formatversion", std::to_string(kFormatVersion));
  if (bare) config.set("core.bare", "true");
  config.save();
  return config;
}

}  // namespace

Repository::Repository(fs::path work_tree, fs::path dir, Config config, std::unique_ptr<Backend> backend)
    : work_tree_(std::move(work_tree)), dir_(std::move(dir)), config_(std::move(config)),
      backend_(std::move(backend)) {
  read_settings();
}

void Repository::read_settings() {
  auto number = [&](const char* key, int& out, int lo, int hi) {
    if (auto v = config_.get(key)) {
      try {
        int n = std::stoi(*v);
        if (n >= lo && n <= hi) out = n;
      } catch (...) {
        throw Error(ErrorCode::BadInput, config_.file().string() + ": " + key + " is not a number");
      }
    }
  };
  number("core.keyframefactor", settings_.keyframe_factor, 1, 1 << 20);
  int floor = int(settings_.keyframe_floor);
  number("core.keyframefloor", floor, 0, 1 << 30);
  settings_.keyframe_floor = floor;
  number("core.compression", settings_.compression_level, 1, 22);
  number("gc.compression", settings_.gc_level, 1, 22);
}

Repository Repository::init(const fs::path& dir_in) {
  std::error_code ec;
  fs::create_directories(dir_in, ec);
  fs::path work = fs::absolute(dir_in).lexically_normal();
  if (work.filename().empty()) work = work.parent_path();
  fs::path dir = work / ".mvcs";
  if (fs::exists(dir / "config"))
    throw Error(ErrorCode::AlreadyExists, "a repository already exists at " + work.string());
  fs::create_directories(dir, ec);
  if (ec) throw Error(ErrorCode::Io, dir.string() + ": " + ec.message());
  auto backend = LmdbBackend::open(dir, true);
  start_history(*backend);
  Config config = write_new_config(dir, false);
  return Repository(work, dir, std::move(config), std::move(backend));
}

namespace {

// A bare repository's directory: a config that says so, beside the store.
bool is_bare_dir(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p / "config", ec) || !fs::exists(p / "data.mdb", ec)) return false;
  try {
    return Config::load(p / "config").get("core.bare") == "true";
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

Repository Repository::init_bare(const fs::path& dir_in) {
  std::error_code ec;
  fs::create_directories(dir_in, ec);
  fs::path dir = fs::absolute(dir_in).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  if (fs::exists(dir / "config") || fs::exists(dir / ".mvcs"))
    throw Error(ErrorCode::AlreadyExists, "a repository already exists at " + dir.string());
  if (!fs::is_directory(dir, ec)) throw Error(ErrorCode::Io, dir.string() + ": cannot create the directory");
  auto backend = LmdbBackend::open(dir, true);
  start_history(*backend);
  Config config = write_new_config(dir, true);
  Repository repo(dir, dir, std::move(config), std::move(backend));
  repo.bare_ = true;
  return repo;
}

Repository Repository::open_at(const fs::path& at, const LmdbOptions& store) {
  fs::path p = fs::absolute(at).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (!fs::exists(p / ".mvcs" / "config") && !is_bare_dir(p))
    throw Error(ErrorCode::NotARepository, "not an mvcs repository: " + p.string());
  return open(p, store);
}

fs::path Repository::find_store(const fs::path& start) {
  fs::path p = fs::absolute(start).lexically_normal();
  for (;;) {
    if (fs::exists(p / ".mvcs" / "config")) return p / ".mvcs";
    if (is_bare_dir(p)) return p;
    if (!p.has_parent_path() || p.parent_path() == p)
      throw Error(ErrorCode::NotARepository, "not an mvcs repository (or any parent up to /): " +
                                                 fs::absolute(start).string());
    p = p.parent_path();
  }
}

Repository Repository::open(const fs::path& start, const LmdbOptions& store) {
  fs::path dir = find_store(start);
  bool bare = dir.filename() != ".mvcs" || is_bare_dir(dir);
  fs::path p = bare ? dir : dir.parent_path();
  Config config = Config::load(dir / "config");
  auto version = config.get("core.formatversion");
  int v = 0;
  try {
    v = version ? std::stoi(*version) : 0;
  } catch (...) {
  }
  if (v < 1)
    throw Error(ErrorCode::UnsupportedFormat, (dir / "config").string() + ": core.formatversion is missing or invalid");
  if (v > kFormatVersion)
    throw Error(ErrorCode::UnsupportedFormat,
                "repository format version " + std::to_string(v) + " is newer than this mvcs supports (" +
                    std::to_string(kFormatVersion) + "); upgrade mvcs to use " + p.string());
  auto backend = LmdbBackend::open(dir, false, store);
  Repository repo(p, dir, std::move(config), std::move(backend));
  repo.bare_ = bare;
  repo.format_version_ = v;
  return repo;
}

void Repository::record_format_version() {
  if (format_version_ >= kFormatVersion) return;
  config_.set("core.formatversion", std::to_string(kFormatVersion));
  config_.save();
  format_version_ = kFormatVersion;
}

Repository Repository::in_memory(const fs::path& work_tree) {
  fs::path work = fs::absolute(work_tree).lexically_normal();
  auto backend = std::make_unique<MemoryBackend>();
  start_history(*backend);
  Config config;
  config.set("core.formatversion", std::to_string(kFormatVersion));
  return Repository(work, work / ".mvcs", std::move(config), std::move(backend));
}

}  // namespace mvcs::vcs

#include <iostream>

#include "commands/Commands.h"
#include "commands/JsonWriter.h"
#include "commands/UserPaths.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"
#include "objects/SignatureDate.h"
#include "vcs/history/ReadObject.h"

namespace mvcs::commands {
namespace {

const char* kind_name(objects::EntryKind k) {
  return k == objects::EntryKind::Mesh ? "mesh" : k == objects::EntryKind::Tree ? "tree" : "blob";
}

void write_runs(JsonWriter& w, const char* key, const std::vector<objects::Run>& runs) {
  w.key(key).begin_array();
  for (const auto& r : runs) {
    w.begin_object().field("length", uint64_t(r.length)).field("added", r.added);
    if (!r.added) w.field("parent_start", uint64_t(r.parent_start));
    w.end_object();
  }
  w.end_array();
}

void print_json(const vcs::NamedObject& n) {
  JsonWriter w;
  const auto& o = n.object;
  w.begin_object().field("id", n.id.hex()).field("type", std::string(type_name(o.type)))
      .field("size", uint64_t(o.bytes.size())).field("stored_size", uint64_t(n.stored_size));
  switch (o.type) {
    case objects::ObjectType::Blob: break;
    case objects::ObjectType::Commit: {
      auto c = objects::decode_commit(o.bytes);
      w.field("tree", c.tree.hex()).key("parents").begin_array();
      for (const auto& p : c.parents) w.value(p.hex());
      w.end_array().field("author", c.author.name + " <" + c.author.email + ">").field("time", c.author.time)
          .field("message", c.message).field("operations", uint64_t(c.operations.size()));
      break;
    }
    case objects::ObjectType::Tree: {
      w.key("entries").begin_array();
      for (const auto& e : objects::decode_tree(o.bytes).entries) {
        w.begin_object().path_field("name", e.name).field("kind", kind_name(e.kind)).field("id", e.id.hex())
            .field("executable", e.executable);
        if (e.kind == objects::EntryKind::Mesh) w.field("content", e.content.hex());
        w.end_object();
      }
      w.end_array();
      break;
    }
    case objects::ObjectType::Tag: {
      auto t = objects::decode_tag(o.bytes);
      w.field("object", t.object.hex()).field("name", t.name).field("tagger", t.tagger.name).field("message", t.message);
      break;
    }
    case objects::ObjectType::MeshDelta: {
      auto d = objects::decode_delta(o.bytes);
      w.key("base");
      d.base ? w.value(d.base->hex()) : w.null();
      w.field("result", d.result.hex()).field("depth", d.depth).field("faces_added", d.faces_added)
          .field("faces_deleted", d.faces_deleted).field("override_faces", uint64_t(d.override_faces.size()));
      write_runs(w, "vertex_runs", d.vertex_runs);
      write_runs(w, "face_runs", d.face_runs);
      break;
    }
    case objects::ObjectType::MeshSnapshot: {
      auto m = objects::decode_snapshot(o.bytes);
      w.field("vertices", uint64_t(m.vertex_count())).field("faces", uint64_t(m.face_count()));
      break;
    }
  }
  w.end_object();
  std::cout << w.str() << "\n";
}

void print_human(const vcs::NamedObject& n) {
  const auto& o = n.object;
  switch (o.type) {
    case objects::ObjectType::Blob: std::cout << o.bytes; return;
    case objects::ObjectType::Commit: {
      auto c = objects::decode_commit(o.bytes);
      std::cout << "tree " << c.tree.hex() << "\n";
      for (const auto& p : c.parents) std::cout << "parent " << p.hex() << "\n";
      std::cout << "author " << c.author.name << " <" << c.author.email << "> " << format_date(c.author) << "\n"
                << "committer " << c.committer.name << " <" << c.committer.email << "> " << format_date(c.committer)
                << "\n";
      if (!c.operations.empty()) std::cout << "operations " << c.operations.size() << "\n";
      std::cout << "\n" << c.message;
      return;
    }
    case objects::ObjectType::Tree:
      for (const auto& e : objects::decode_tree(o.bytes).entries)
        std::cout << kind_name(e.kind) << (e.executable ? " x " : "   ") << e.id.hex() << "\t" << e.name << "\n";
      return;
    case objects::ObjectType::Tag: {
      auto t = objects::decode_tag(o.bytes);
      std::cout << "object " << t.object.hex() << "\ntype " << type_name(t.type) << "\ntag " << t.name << "\ntagger "
                << t.tagger.name << " <" << t.tagger.email << "> " << format_date(t.tagger) << "\n\n" << t.message;
      return;
    }
    case objects::ObjectType::MeshDelta: {
      auto d = objects::decode_delta(o.bytes);
      std::cout << "base " << (d.base ? d.base->hex() : "none") << "\nresult " << d.result.hex() << "\ndepth "
                << d.depth << "\nfaces added " << d.faces_added << "\nfaces deleted " << d.faces_deleted
                << "\nruns " << d.vertex_runs.size() << " vertex, " << d.face_runs.size() << " face\n"
                << "stored " << n.stored_size << " bytes (" << o.bytes.size() << " uncompressed)\n";
      return;
    }
    case objects::ObjectType::MeshSnapshot: {
      auto m = objects::decode_snapshot(o.bytes);
      std::cout << "mesh " << m.vertex_count() << " vertices, " << m.face_count() << " faces\n";
      return;
    }
  }
}

}  // namespace

int cmd_cat_object(Args& a) {
  CLI::App app{"Print a stored object: blobs as their bytes, other kinds decoded.", "cat-object"};
  std::string name;
  bool quiet = false, json = false, type_only = false;
  app.add_option("object", name, "Object id (full or unique prefix) or ref")->required();
  app.add_flag("--json", json, "Print the decoded object as JSON (docs/json.md)");
  app.add_flag("-t", type_only, "Print only the object's type");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    vcs::NamedObject n = vcs::read_object(repo, name);
    if (type_only) std::cout << type_name(n.object.type) << "\n";
    else if (json) print_json(n);
    else print_human(n);
    return kOk;
  });
}

}  // namespace mvcs::commands

#include "core/meshflow/Clusters.h"

#include <functional>
#include <unordered_map>

namespace mvcs::core::meshflow {

namespace {

using Seq = std::vector<Cluster>;

bool is_view(const std::string& k) { return k == "cam" || k == "vis" || k == "view"; }
bool is_topo(const std::string& k) { return k.rfind("topo", 0) == 0; }
bool is_edit(const std::string& k) { return k == "trans" || is_topo(k); }

struct Rule {
  std::function<bool(const Cluster&)> head;
  std::function<bool(const Cluster& head, const Cluster& c)> member;
  bool views_between = true;
  size_t max_members = 0;  // 0: any number
  // What the merged cluster acts as, from its head and its last member.
  std::function<void(Cluster& merged, const Cluster& head, const Cluster& last)> result;
};

Seq apply(const Seq& in, const Rule& r) {
  Seq out;
  size_t n = in.size();
  for (size_t i = 0; i < n;) {
    if (!r.head(in[i])) {
      out.push_back(in[i++]);
      continue;
    }
    Cluster cur = in[i];
    const Cluster& head = in[i];
    size_t j = i + 1, members = 0;
    const Cluster* last = nullptr;
    while (r.max_members == 0 || members < r.max_members) {
      size_t k = j;
      if (r.views_between)
        while (k < n && is_view(in[k].kind)) ++k;
      if (k >= n || !r.member(head, in[k])) break;
      for (size_t x = j; x <= k; ++x) cur.ops.insert(cur.ops.end(), in[x].ops.begin(), in[x].ops.end());
      last = &in[k];
      ++members;
      j = k + 1;
    }
    if (last) r.result(cur, head, *last);
    out.push_back(std::move(cur));
    i = j;
  }
  return out;
}

void keep_head(Cluster&, const Cluster&, const Cluster&) {}

Seq remove_undone(const std::vector<Operation>& ops) {
  std::vector<uint32_t> kept;
  std::unordered_map<uint32_t, size_t> last_at;  // state -> index in kept of its run's end
  for (uint32_t k = 0; k < ops.size(); ++k) {
    uint32_t s = ops[k].state;
    auto it = last_at.find(s);
    if (it != last_at.end() && ops[kept.back()].state != s) {
      // Back to the state after kept[p], with a change since: drop what came after it.
      size_t p = it->second;
      while (kept.size() > p + 1) {
        size_t i = kept.size() - 1;
        uint32_t t = ops[kept[i]].state;
        if (last_at[t] == i) {
          if (i > 0 && ops[kept[i - 1]].state == t) last_at[t] = i - 1;
          else last_at.erase(t);
        }
        kept.pop_back();
      }
      continue;
    }
    last_at[s] = kept.size();
    kept.push_back(k);
  }
  Seq out;
  for (uint32_t k : kept) out.push_back({{k}, ops[k].tag, ops[k].op});
  return out;
}

}  // namespace

std::vector<std::vector<Cluster>> cluster_levels(const std::vector<Operation>& ops) {
  std::vector<Seq> levels(kLevels);
  for (uint32_t k = 0; k < ops.size(); ++k) levels[0].push_back({{k}, ops[k].tag, ops[k].op});
  levels[1] = remove_undone(ops);
  auto kind_is = [](const char* k) { return [k](const Cluster& c) { return c.kind == k; }; };
  auto member_kind = [](const char* k) { return [k](const Cluster&, const Cluster& c) { return c.kind == k; }; };
  auto become = [](const char* kind, const char* op) {
    return [kind, op](Cluster& m, const Cluster&, const Cluster&) {
      m.kind = kind;
      m.op = op;
    };
  };
  // 2: cam runs.
  levels[2] = apply(levels[1], {kind_is("cam"), member_kind("cam"), false, 0, become("cam", "cam")});
  // 3: view runs.
  levels[3] = apply(levels[2], {[](const Cluster& c) { return is_view(c.kind); },
                                [](const Cluster&, const Cluster& c) { return is_view(c.kind); }, false, 0,
                                become("view", "view")});
  // 4: select (view select)*.
  levels[4] = apply(levels[3], {kind_is("select"), member_kind("select"), true, 0, become("select", "select")});
  // 5: select (view)* edit, one edit.
  levels[5] = apply(levels[4], {kind_is("select"), [](const Cluster&, const Cluster& c) { return is_edit(c.kind); },
                                true, 1, [](Cluster& m, const Cluster&, const Cluster& last) {
                                  m.kind = last.kind;
                                  m.op = last.op;
                                }});
  // 6: transform runs.
  levels[6] = apply(levels[5], {kind_is("trans"), member_kind("trans"), true, 0, become("trans", "transform")});
  // 7: runs of the same operation.
  levels[7] = apply(levels[6], {[](const Cluster& c) { return !is_view(c.kind); },
                                [](const Cluster& h, const Cluster& c) { return c.op == h.op && c.kind == h.kind; },
                                true, 0, keep_head});
  // 8: topology with the transforms after it.
  levels[8] = apply(levels[7], {[](const Cluster& c) { return is_topo(c.kind); }, member_kind("trans"), true, 0,
                                keep_head});
  // 9: topo_a with the topo_b after it.
  levels[9] = apply(levels[8], {kind_is("topo_a"), member_kind("topo_b"), true, 0, keep_head});
  // 10: runs of level-9 clusters: neighbours led by the same operation, views between.
  levels[10] = apply(levels[9], {[](const Cluster& c) { return !is_view(c.kind); },
                                 [](const Cluster& h, const Cluster& c) { return c.op == h.op && c.kind == h.kind; },
                                 true, 0, keep_head});
  return levels;
}

}  // namespace mvcs::core::meshflow

// `mvcs summarize --images DIR`: one render per step (DIR/step_NN.png, NN from 01) of the
// mesh after the step, the faces it added in the added colour, deeper by the strength of
// the change (a vertex's distance to the surface the step deleted, ch. 3.5; both from
// core/depgraph/StepMesh.h), the faces it deleted as a wire ghost in the deleted colour,
// and a contact sheet of them all (DIR/summary.png). Every step is framed by one camera
// and scale (the box of all the level's meshes and ghosts), so panels compare; each is
// titled with the path, the step's commits and its last subject. The level's step
// meshes are all held at once. Throws render::RenderError when rendering fails,
// vcs::Error(Io) naming the file when writing does.
#pragma once

#include <filesystem>
#include <vector>

#include "vcs/base/Progress.h"
#include "vcs/history/PathSummary.h"

namespace mvcs::commands {

// Returns the files written.
std::vector<std::filesystem::path> write_summary_images(const vcs::PathSummary& s,
                                                        const std::vector<std::vector<uint32_t>>& steps,
                                                        const std::filesystem::path& dir,
                                                        vcs::Progress* progress = nullptr);

}  // namespace mvcs::commands

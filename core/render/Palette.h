// The one palette of every picture mvcs draws. A kind of change has one colour wherever
// it is shown: the two-way diff picture (DiffPicture.h), the three-way picture and its
// close-ups (ThreeWayPicture.h, CloseUps.h), and the blame, merge and summary pictures
// (vcs/pictures). Pictures take their colours from here and nowhere else.
//
//   unchanged          neutral gray; also "no colour of its own" for a face or vertex
//   deleted            red
//   added              green
//   moved              blue (pictures scale the saturation by how far: blend() from gray)
//   attributes         orange: uv, normals or material changed, corners in place
//   conflict           yellow
//   strong change      gold: where added surface lies farthest from what a step deleted
//                      (the summary shades added green towards it)
//   ours / theirs      a three-way picture tells the sides apart by brightness: ours'
//                      edits in light tints of the colours above, theirs' in dark tints
//   age                blame: dark blue (oldest) through teal and yellow to red (newest)
//   distance           compare's heat map: black (none) through blue, green, red to dark red
//   workflow           compare: the thesis's red, green, yellow, blue, purple, then more
//   label              compare's finals: a fixed colour per face label; unmatched dark red
//
// Background, edges and text ink are here too, so that every picture reads alike.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/render/Image.h"

namespace mvcs::core::render {

inline constexpr Rgba kNeutralGray{190, 190, 190, 255};
inline constexpr Rgba kDeletedRed{220, 50, 40, 255};
inline constexpr Rgba kAddedGreen{50, 180, 70, 255};
inline constexpr Rgba kMovedBlue{40, 90, 230, 255};
inline constexpr Rgba kAttributeOrange{240, 150, 30, 255};
inline constexpr Rgba kConflictYellow{250, 215, 20, 255};
inline constexpr Rgba kStrongChangeGold{235, 175, 30, 255};

inline constexpr Rgba kOursAddedGreen{150, 230, 140, 255};
inline constexpr Rgba kTheirsAddedGreen{15, 115, 40, 255};
inline constexpr Rgba kOursDeletedRed{255, 150, 140, 255};
inline constexpr Rgba kTheirsDeletedRed{150, 15, 20, 255};
inline constexpr Rgba kOursMovedBlue{120, 175, 255, 255};
inline constexpr Rgba kTheirsMovedBlue{20, 35, 165, 255};

inline constexpr Rgba kBackgroundWhite{255, 255, 255, 255};
inline constexpr Rgba kEdgeInk{40, 40, 40, 255};
inline constexpr Rgba kDarkInk{20, 20, 20, 255};    // text on light backgrounds
inline constexpr Rgba kLightInk{235, 235, 235, 255};  // text on dark backgrounds
inline constexpr Rgba kRuleGray{200, 200, 200, 255};  // lines between rows of a picture

// Dark or light ink, whichever reads better on `background`.
Rgba ink_on(Rgba background);

// Blame's age ramp at t in [0, 1] (clamped): 0 the oldest, 1 the newest.
Rgba age_color(double t);

// The heat map's ramp at t in [0, 1] (clamped), linear between black, blue, green, red
// and dark red (thesis ch. 5.6): 0 no distance, 1 the largest.
Rgba distance_color(double t);

// Workflow w's colour (thesis ch. 5.6: red, green, yellow, blue, purple; then others).
Rgba workflow_color(size_t w);

// A face label's colour, the same for one label everywhere, never near kUnmatchedDarkRed.
Rgba label_color(uint64_t label);
inline constexpr Rgba kUnmatchedDarkRed{110, 0, 0, 255};

}  // namespace mvcs::core::render

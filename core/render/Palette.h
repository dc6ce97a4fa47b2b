// The one palette of every picture mvcs draws. A kind of change has one colour wherever
// it is shown: the two-way diff picture (DiffPicture.h), the three-way picture and its
// close-ups (ThreeWayPicture.h, CloseUps.h), and the blame, merge and summary pictures
// (vcs/pictures). Pictures take their colours from here and nowhere else.
//
// The seven colours of change are Okabe and Ito's colour-blind-safe set ("Color Universal
// Design", 2008): each stays distinct from the others and from the neutral gray under
// protanopia, deuteranopia and tritanopia, by hue and by lightness.
//
//   unchanged          neutral gray; also "no colour of its own" for a face or vertex
//   deleted            vermillion
//   added              bluish green
//   moved              blue; move_color() shades from gray by how far, relative to the
//                      largest move shown, with a floor so that the smallest move shows
//   attributes         reddish purple: uv, normals or material changed, corners in place
//   conflict           yellow
//   ours / theirs      orange / sky blue: a three-way picture colours each side's edits
//                      (faces it replaced on base, faces it made on its own mesh and on
//                      the merged one, vertices it moved) in that side's colour
//   marked vertex      black cross on a white rim: a diff's merged or split vertices
//   age                blame: a perceptual ramp (viridis) from dark purple (oldest)
//                      through blue and green to yellow (newest), lightness rising evenly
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
inline constexpr Rgba kDeleted{213, 94, 0, 255};       // Okabe-Ito vermillion
inline constexpr Rgba kAdded{0, 158, 115, 255};        // bluish green
inline constexpr Rgba kMoved{0, 114, 178, 255};        // blue
inline constexpr Rgba kAttributes{204, 121, 167, 255}; // reddish purple
inline constexpr Rgba kConflict{240, 228, 66, 255};    // yellow
inline constexpr Rgba kOurs{230, 159, 0, 255};         // orange
inline constexpr Rgba kTheirs{86, 180, 233, 255};      // sky blue

inline constexpr Rgba kMarkBlack{0, 0, 0, 255};      // crosses on marked vertices

inline constexpr Rgba kBackgroundWhite{255, 255, 255, 255};
inline constexpr Rgba kEdgeInk{40, 40, 40, 255};
inline constexpr Rgba kDarkInk{20, 20, 20, 255};    // text on light backgrounds
inline constexpr Rgba kLightInk{235, 235, 235, 255};  // text on dark backgrounds
inline constexpr Rgba kRuleGray{200, 200, 200, 255};  // lines between rows of a picture

// Dark or light ink, whichever reads better on `background`.
Rgba ink_on(Rgba background);

// The least share of `hue` in a moved vertex's colour: a move of a thousandth of the
// largest still reads as a move.
inline constexpr double kMoveFloor = 0.45;

// A vertex that moved `fraction` (0..1, clamped) of the largest move shown: gray for 0,
// else gray blended towards `hue` by kMoveFloor + (1 - kMoveFloor) * fraction.
Rgba move_color(Rgba hue, double fraction);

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

#pragma once
// The shape of a formation of several followers (SPEC section 11). In a chain, follower k tracks
// follower k-1 (the first tracks the leader) at the desired distance. In a wedge, follower k
// tracks a slot fixed in the leader's frame: slot 0 straight behind at the desired distance (the
// paper's follower), slots 1 and 2 behind to the left and right, slot 3 behind slot 0. Where the
// passage is narrower than the wedge, the wedge closes to a column (wedgeSqueeze below): each
// follower k >= 1 then tracks its predecessor as in a chain, and in between a blend of the two.
#include <string>

#include "collision/geometry.hpp"

namespace fb {

enum class FormationShape { kChain, kWedge };
inline constexpr int kMaxFollowers = 4;

struct FormationSettings {
  int followers = 1;                    ///< 1 to kMaxFollowers
  FormationShape shape = FormationShape::kChain;
  double wedge_back_m = 0.75;           ///< how far the wing slots (1, 2) sit behind the leader
  double wedge_lateral_m = 0.90;        ///< and to its side
  double squeeze_margin_m = 0.10;       ///< the rim clearance a wing keeps inside the leader's clearance
  double squeeze_ramp_m = 0.30;         ///< the wings open over this much more clearance
  bool operator==(const FormationSettings& o) const {
    return followers == o.followers && shape == o.shape && wedge_back_m == o.wedge_back_m &&
           wedge_lateral_m == o.wedge_lateral_m && squeeze_margin_m == o.squeeze_margin_m &&
           squeeze_ramp_m == o.squeeze_ramp_m;
  }
  bool several() const { return followers > 1; }
};

/// chain or wedge.
const char* formationName(FormationShape s);
/// Throws std::invalid_argument for a name other than chain or wedge.
FormationShape parseFormation(const std::string& name);
/// Throws std::invalid_argument for a follower count outside [1, 4] or a wedge setting out of
/// range (lengths finite, positive and at most 3 m; the margin in [0, 1] m).
void validate(const FormationSettings& f);

/// How open the wedge is, in [0, 1] (1: the full wedge, 0: a column), from the centre clearance
/// c of the leader's pose as the followers receive it (the leader sends it with its pose). The
/// full wedge needs c_full = lateral + radius + margin (a wing's rim squeeze_margin_m inside the
/// clearance); below c_full - ramp it is a column, and in between it opens linearly:
/// squeeze = clamp((c - c_full + ramp) / ramp, 0, 1). A half-open wing (lateral s * lateral) still
/// keeps its margin, since ramp <= lateral.
double wedgeSqueeze(const FormationSettings& f, double leader_clearance_m, double robot_radius_m);

/// Where follower k's target sits in the leader's frame (x forward, y left) for a standing
/// formation: a chain's, and a wedge's slot 0, (-d_des, 0) (a chain's k >= 1: behind its
/// predecessor); a wedge's slot k >= 1 moves from its column place (-(k + 1) d_des, 0) at squeeze 0
/// to its wedge place at squeeze 1 (slots 1, 2: (-back, +-lateral); slot 3: (-2 d_des, 0)).
Vec2 slotOffset(const FormationSettings& f, double d_des_m, int k, double squeeze);

}  // namespace fb

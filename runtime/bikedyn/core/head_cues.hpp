// The rider-head cueing signals of a model that has the generated head_cues kernel (the
// motorcycle): what a motion simulator's washout filter reads at the rider's head (the
// specific force a - g and the rear frame's angular velocity and angular acceleration, in
// the rear frame's axes x forward, y left, z up) and what its visuals read (the head's
// position and velocity in the road's axes, z up). The kernel takes the accelerations
// u' = M^-1 f; the functions here get them from one right-hand side of the system, so the
// signals belong to the state and inputs given, as the model's outputs do.
#pragma once

#include <type_traits>

namespace bikedyn {

// Whether a generated model view has the head_cues kernel.
template <class Model, class = void>
struct HasHeadCues : std::false_type {};
template <class Model>
struct HasHeadCues<Model, std::void_t<decltype(&Model::head_cues)>> : std::true_type {};
template <class Model>
inline constexpr bool kHasHeadCues = HasHeadCues<Model>::value;

// The cueing signals (Model::Cue:: indices, Model::head_cues_names()) at (t, x) with the
// system's inputs at t: 0, or the status of the right-hand side or of the kernel (the
// system's last_error() names a failing right-hand side). No heap, no exceptions.
template <class System>
int head_cues(System& sys, double t, const double* x, double* cues) {
  using Model = typename System::Model;
  static_assert(kHasHeadCues<Model>, "this model has no head_cues kernel");
  constexpr int kNq = System::kNq, kNu = System::kNu;
  typename System::State xdot;
  int s = sys.rhs(t, x, xdot.data());
  if (s) return s;
  double in[System::kNin > 0 ? System::kNin : 1];
  sys.inputs_at(t, x, in);
  return Model::head_cues(t, x, x + kNq, x + kNq + kNu, in, sys.parameters().data(), sys.terms(), xdot.data() + kNq,
                          cues);
}

}  // namespace bikedyn

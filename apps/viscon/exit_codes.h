// Exit statuses of the viscon command line (documented in docs/CLI.md).
#pragma once

namespace viscon::app {

inline constexpr int kExitOk = 0;        ///< success (for `plan`: a plan was found)
inline constexpr int kExitInternal = 1;  ///< an internal error (a bug): please report it
inline constexpr int kExitBadInput = 2;  ///< bad input or usage: the message says what
inline constexpr int kExitNoPlan = 3;    ///< `plan`: no plan exists or none was found
inline constexpr int kExitTrialsFailed = 4;  ///< `simulate`: some trials failed (reported)
/// `servo`: the task did not succeed (tracking band left, no convergence, image lost,
/// degenerate view, unreachable start, time limit); the printed outcome says which.
inline constexpr int kExitServoFailed = 5;
/// SIGINT (Ctrl-C) or SIGTERM: the command stopped, said what it had done, and left no
/// output file (128 + SIGINT, the shell's convention).
inline constexpr int kExitInterrupted = 130;

}  // namespace viscon::app

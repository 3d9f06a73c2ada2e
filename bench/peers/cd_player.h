// Chart 2's events: the CD player of Boost.SML's "simple" benchmark (5 states, 12 transitions,
// 6 events) and the 11-event cycle that benchmark sends, which takes 9 of the 12 transitions and
// ends where it began (in Empty). SML calls the state Paused "Pause" (scc's Flat5 too); the
// peers cannot, Pause is an event.
#pragma once

namespace peers {

enum class Cd : unsigned char { OpenClose, CdDetected, Play, Pause, EndPause, Stop };

inline constexpr int kCycleLength = 11;
inline constexpr Cd kCycle[kCycleLength] = {
    Cd::OpenClose,   // Empty -> Open
    Cd::OpenClose,   // Open -> Empty
    Cd::CdDetected,  // Empty -> Stopped
    Cd::Play,        // Stopped -> Playing
    Cd::Pause,       // Playing -> Paused
    Cd::EndPause,    // Paused -> Playing
    Cd::Pause,       // Playing -> Paused
    Cd::Stop,        // Paused -> Stopped
    Cd::Stop,        // Stopped -> Stopped
    Cd::OpenClose,   // Stopped -> Open
    Cd::OpenClose,   // Open -> Empty
};

// The position after k in the cycle, without a division per event.
inline int nextInCycle(int k) {
  return k + 1 == kCycleLength ? 0 : k + 1;
}

}  // namespace peers

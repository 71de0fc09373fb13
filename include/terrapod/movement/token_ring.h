// The paper's token passing protocol for Rules 1 and 2 of the free gait ("Gait generation").
//
// Each leg shares one token with each of its two neighbours on the ring. A leg may step only
// while it holds both of its tokens (Rule 2: its neighbours have stepped more recently) and both
// neighbours are on the ground (Rule 1: never two neighbours raised together). As soon as it
// steps, it gives both tokens back to its neighbours. There is no central scheduler: a leg reads
// only its two tokens and its two neighbours.
//
// A higher level may impose a step instead (MovementLevel's imposed step order): Stepped() then
// leaves both tokens with the neighbours whoever held them, which is what Rule 2 would record
// (both neighbours have now stepped less recently than the leg), so Rule 2 resumes from a
// consistent ring. Such a step may change the winding (below); it never deadlocks the ring.
//
// Exchanging every token inverts the step sequence (the paper's sudden inversion of direction).
// From an arbitrary start the paper expects a tripod gait to emerge; it does from every
// distribution of zero winding (Winding()), and from no other: Rule 2 never changes the winding.
// The two rotational distributions, in which every leg holds exactly one token, all pointing
// the same way round the ring, are a deadlock: no leg can ever step. BreakDeadlock() hands the
// leg that stepped least recently its missing token, as Rule 2 would have it.
//
// Plain fixed-size state: copyable, no allocation.
#pragma once

#include <array>

#include "terrapod/model/robot_model.h"

namespace terrapod {

class TokenRing {
 public:
  // `ring` lists the legs (0-based) around the body; `leg_count` of them. Token k lies between
  // ring[k] and ring[k + 1]. Every token starts with the leg after it on the ring
  // (ring[k + 1]), except as SetHolder changes it.
  TokenRing(const std::array<int, kMaxLegs>& ring, int leg_count) noexcept;
  TokenRing() = default;  // an empty ring, to be assigned

  // Initial distribution in which exactly the given legs hold both their tokens. The legs must
  // be pairwise non-neighbours and cover every token; returns false (and changes nothing)
  // otherwise. {1, 4, 5} in the paper's numbering starts a tripod gait.
  bool GiveBothTokensTo(const std::array<bool, kMaxLegs>& legs) noexcept;

  // The leg holding token k, and a way to set it (for arbitrary initial distributions).
  int Holder(int token) const noexcept { return holder_[token]; }
  void SetHolder(int token, bool to_later_leg) noexcept;
  // Initial distribution in which token k is held by holders[k] (0-based legs). Each must be one
  // of the two legs sharing its token, and some leg must end up holding both (not a deadlock);
  // returns false (and changes nothing) otherwise.
  bool SetHolders(const std::array<int, kMaxLegs>& holders) noexcept;

  bool HoldsBothTokens(int leg) const noexcept;
  // Rule 1: both ring neighbours of the leg are on the ground.
  bool NeighboursOnGround(int leg, const std::array<bool, kMaxLegs>& on_ground) const noexcept;
  // Rule 2 by the tokens, and Rule 1 by what the neighbours are doing.
  bool MayStep(int leg, const std::array<bool, kMaxLegs>& on_ground) const noexcept;
  // The leg steps: both its tokens end with its neighbours (for a step of Rule 2 it held both;
  // for an imposed step a neighbour may hold one already, and keeps it).
  void Stepped(int leg) noexcept;
  // Every token goes to the other leg that shares it.
  void ExchangeAll() noexcept;
  // True if no leg holds both its tokens (nobody could ever step).
  bool Deadlocked() const noexcept;
  // Resolves a deadlock: the leg whose last step is oldest (`last_step` in any monotonic unit)
  // receives its missing token.
  void BreakDeadlock(const std::array<double, kMaxLegs>& last_step) noexcept;

  // The winding of the distribution: the number of tokens held by the later of their two legs
  // minus the number held by the earlier. A step of Rule 2 never changes it (the leg hands one
  // token each way), ExchangeAll negates it. Only a zero winding lets half the legs hold both
  // tokens at once, so only then can a tripod gait emerge; a winding of +-(n - 2) keeps a single
  // step running round the ring, and +-n is the deadlock.
  int Winding() const noexcept;

  // The two ring neighbours of a leg and the tokens it shares with them.
  std::array<int, 2> Neighbours(int leg) const noexcept;

 private:
  // tokens of a leg: the one before it on the ring and the one after it
  std::array<int, 2> TokensOf(int leg) const noexcept;

  int leg_count_ = 0;
  std::array<int, kMaxLegs> ring_{};
  std::array<int, kMaxLegs> position_{};  // where each leg is on the ring
  std::array<int, kMaxLegs> holder_{};    // leg holding token k
};

}  // namespace terrapod

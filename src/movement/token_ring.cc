#include "terrapod/movement/token_ring.h"

namespace terrapod {

TokenRing::TokenRing(const std::array<int, kMaxLegs>& ring, int leg_count) noexcept
    : leg_count_(leg_count), ring_(ring) {
  for (int k = 0; k < leg_count_; ++k) position_[ring_[k]] = k;
  for (int k = 0; k < leg_count_; ++k) holder_[k] = ring_[(k + 1) % leg_count_];
}

std::array<int, 2> TokenRing::TokensOf(int leg) const noexcept {
  const int k = position_[leg];
  return {(k + leg_count_ - 1) % leg_count_, k};  // shared with the leg before, the leg after
}

std::array<int, 2> TokenRing::Neighbours(int leg) const noexcept {
  const int k = position_[leg];
  return {ring_[(k + leg_count_ - 1) % leg_count_], ring_[(k + 1) % leg_count_]};
}

void TokenRing::SetHolder(int token, bool to_later_leg) noexcept {
  holder_[token] = ring_[(token + (to_later_leg ? 1 : 0)) % leg_count_];
}

bool TokenRing::SetHolders(const std::array<int, kMaxLegs>& holders) noexcept {
  for (int k = 0; k < leg_count_; ++k) {
    if (holders[k] != ring_[k] && holders[k] != ring_[(k + 1) % leg_count_]) return false;
  }
  const std::array<int, kMaxLegs> before = holder_;
  holder_ = holders;
  if (Deadlocked()) {
    holder_ = before;
    return false;
  }
  return true;
}

bool TokenRing::GiveBothTokensTo(const std::array<bool, kMaxLegs>& legs) noexcept {
  std::array<int, kMaxLegs> holder{};
  std::array<bool, kMaxLegs> given{};
  for (int leg = 0; leg < leg_count_; ++leg) {
    if (!legs[leg]) continue;
    for (int token : TokensOf(leg)) {
      if (given[token]) return false;  // two chosen legs are neighbours
      given[token] = true;
      holder[token] = leg;
    }
  }
  for (int k = 0; k < leg_count_; ++k) {
    if (!given[k]) return false;  // a token nobody chosen shares
  }
  holder_ = holder;
  return true;
}

bool TokenRing::HoldsBothTokens(int leg) const noexcept {
  const std::array<int, 2> tokens = TokensOf(leg);
  return holder_[tokens[0]] == leg && holder_[tokens[1]] == leg;
}

bool TokenRing::NeighboursOnGround(int leg,
                                   const std::array<bool, kMaxLegs>& on_ground) const noexcept {
  for (int neighbour : Neighbours(leg)) {
    if (!on_ground[neighbour]) return false;
  }
  return true;
}

bool TokenRing::MayStep(int leg, const std::array<bool, kMaxLegs>& on_ground) const noexcept {
  return HoldsBothTokens(leg) && NeighboursOnGround(leg, on_ground);
}

void TokenRing::Stepped(int leg) noexcept {
  const std::array<int, 2> tokens = TokensOf(leg);
  const std::array<int, 2> neighbours = Neighbours(leg);
  holder_[tokens[0]] = neighbours[0];
  holder_[tokens[1]] = neighbours[1];
}

void TokenRing::ExchangeAll() noexcept {
  for (int k = 0; k < leg_count_; ++k) {
    const int before = ring_[k], after = ring_[(k + 1) % leg_count_];
    holder_[k] = holder_[k] == before ? after : before;
  }
}

int TokenRing::Winding() const noexcept {
  int winding = 0;
  for (int k = 0; k < leg_count_; ++k) {
    winding += holder_[k] == ring_[(k + 1) % leg_count_] ? 1 : -1;
  }
  return winding;
}

bool TokenRing::Deadlocked() const noexcept {
  for (int leg = 0; leg < leg_count_; ++leg) {
    if (HoldsBothTokens(leg)) return false;
  }
  return true;
}

void TokenRing::BreakDeadlock(const std::array<double, kMaxLegs>& last_step) noexcept {
  if (!Deadlocked()) return;
  int oldest = 0;
  for (int leg = 1; leg < leg_count_; ++leg) {
    if (last_step[leg] < last_step[oldest]) oldest = leg;
  }
  for (int token : TokensOf(oldest)) holder_[token] = oldest;
}

}  // namespace terrapod

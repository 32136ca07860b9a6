#pragma once
// A body side of the hmc model and the per-side arrays indexed by it. Left is the subject's left
// (world −x in the zero pose), index 0; right is index 1 (the layout of every per-side array).
#include <array>
#include <cstddef>

namespace mmmsim::tracker {

enum class Side : int { Left = 0, Right = 1 };

/// Both sides in index order, for `for (Side side : kSides)`.
inline constexpr std::array<Side, 2> kSides{Side::Left, Side::Right};

/// The array index of a side (0 = left, 1 = right).
inline constexpr std::size_t sideIndex(Side side) { return static_cast<std::size_t>(side); }

/// One value per side, indexed by Side ([0] left, [1] right; integer indices still work for code
/// that walks the array as a whole).
template <class T>
struct PerSide : std::array<T, 2> {
  using std::array<T, 2>::operator[];
  constexpr T& operator[](Side side) { return (*this)[sideIndex(side)]; }
  constexpr const T& operator[](Side side) const { return (*this)[sideIndex(side)]; }
};

}  // namespace mmmsim::tracker

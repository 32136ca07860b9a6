#pragma once
// The default body height of the MMM subject, wherever a height is not given (models, file
// formats without one, the CLI). In core because the file formats below models (KIT XML) need it.

namespace mmmsim {

/// Default MMM body height H [m] (the seed's reference subject).
inline constexpr double kDefaultBodyHeight_m = 1.75;

}  // namespace mmmsim

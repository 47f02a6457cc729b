// Clamping to [0, 1] with NaN going to 0, as GL's colour clamps (and Mesa) treat it.
#pragma once

namespace mgl {

inline float clamp_unit(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Mesa's CLAMP(v, 0, 1), where a NaN passes through: its pixel transfer and packing, and
// the raster position's lit colour.
inline float clamp_unit_keep_nan(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

}  // namespace mgl

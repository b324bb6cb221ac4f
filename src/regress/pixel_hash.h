#pragma once
// The pixel hash: SHA-256 of a canonical form of the decoded pixels, so it does not depend on
// how the PNG was encoded (zlib level, filters, interlacing, bit depth or colour type that
// decode to the same RGBA8 values, ancillary chunks, text and time metadata).
//
// Canonical form, hashed as one byte string:
//   "gyrophase-pixels-v1\n"                        20 bytes, the version of this form
//   width, height                                  unsigned 32-bit, big-endian
//   "RGBA8"                                        the channel layout
//   width·height pixels, top row first, each R, G, B, A (8 bits, straight alpha)
// with one normalisation: a fully transparent pixel (A = 0) is hashed as (0, 0, 0, 0), since
// its colour is invisible and encoders (and optimisers) are free to change it.
//
// Failure: InputError (ValidateImage) for an image whose size and buffer disagree.

#include <string>

#include "regress/image.h"

namespace gyrophase::regress {

// 64 lower-case hex digits.
std::string PixelHash(const figure::Image& image);

// True for 64 lower-case hex digits (the form PixelHash returns and manifests store).
bool IsPixelHash(std::string_view text);

// A hash shortened for one-line messages: its first 12 characters and "…" (reports show
// hashes whole).
std::string ShortHash(const std::string& hash);

}  // namespace gyrophase::regress

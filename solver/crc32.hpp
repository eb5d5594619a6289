// SPDX-License-Identifier: MIT
#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib and PNG use
// it): state files end with it. It finds every error burst up to 32 bits
// long, so every damaged byte.

#include <cstdint>
#include <string_view>

namespace ovaldem::solver {

std::uint32_t crc32(std::string_view bytes);

}  // namespace ovaldem::solver

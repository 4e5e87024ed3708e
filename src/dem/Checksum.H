// CRC-32 (IEEE 802.3, the polynomial of zlib and PNG) of a byte string: the
// DEM state file ends with it, so a file changed by hand or cut short is
// refused instead of read (Python's zlib.crc32 gives the same number).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace dem
{

inline std::uint32_t crc32(std::string_view bytes)
{
    static const std::array<std::uint32_t, 256> table = []()
    {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n)
        {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k)
            {
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            }
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFu;
    for (const char byte : bytes)
    {
        c = table[(c ^ std::uint8_t(byte)) & 0xFFu] ^ (c >> 8);
    }
    return c ^ 0xFFFFFFFFu;
}

} // namespace dem

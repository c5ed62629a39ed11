#include "Base64.h"

#include "WorkBudget.h"

#include <array>
#include <cstdint>

namespace phongd {

namespace {

constexpr std::uint8_t kInvalid = 0xff;

constexpr std::array<std::uint8_t, 256> makeTable() {
    std::array<std::uint8_t, 256> table{};
    for (auto& entry : table) entry = kInvalid;
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (std::uint8_t i = 0; i < 64; ++i) table[static_cast<unsigned char>(alphabet[i])] = i;
    return table;
}

constexpr std::array<std::uint8_t, 256> kTable = makeTable();

}  // namespace

std::string encodeBase64(std::string_view bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t bits = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16 |
                                   std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                                   std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
        for (int shift = 18; shift >= 0; shift -= 6) out.push_back(kAlphabet[(bits >> shift) & 63]);
    }
    if (const std::size_t rest = bytes.size() - i; rest > 0) {
        std::uint32_t bits = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
        if (rest == 2) bits |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
        out.push_back(kAlphabet[(bits >> 18) & 63]);
        out.push_back(kAlphabet[(bits >> 12) & 63]);
        out.push_back(rest == 2 ? kAlphabet[(bits >> 6) & 63] : '=');
        out.push_back('=');
    }
    return out;
}

std::optional<std::string> decodeBase64(std::string_view text) {
    // Up to two "=" close the last group; they carry no bits.
    std::size_t length = text.size();
    if (text.size() % 4 == 0) {
        for (int i = 0; i < 2 && length > 0 && text[length - 1] == '='; ++i) --length;
    }
    if (length % 4 == 1) return std::nullopt;  // a lone sextet cannot end a byte
    std::string out;
    out.reserve(length / 4 * 3 + 2);
    std::uint32_t bits = 0;
    int count = 0;
    for (std::size_t i = 0; i < length; ++i) {
        const std::uint8_t sextet = kTable[static_cast<unsigned char>(text[i])];
        if (sextet == kInvalid) return std::nullopt;
        bits = (bits << 6) | sextet;
        if (++count == 4) {
            checkWorkBudget();
            out.push_back(static_cast<char>((bits >> 16) & 0xff));
            out.push_back(static_cast<char>((bits >> 8) & 0xff));
            out.push_back(static_cast<char>(bits & 0xff));
            bits = 0;
            count = 0;
        }
    }
    if (count == 2) {
        out.push_back(static_cast<char>((bits >> 4) & 0xff));
    } else if (count == 3) {
        out.push_back(static_cast<char>((bits >> 10) & 0xff));
        out.push_back(static_cast<char>((bits >> 2) & 0xff));
    }
    return out;
}

}  // namespace phongd

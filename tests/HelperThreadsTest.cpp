// Work shared with helper threads (HelperThreads.h): each piece done once,
// and a failure anywhere thrown to the caller once every helper has stopped.
#include "CompactJson.h"
#include "HelperThreads.h"
#include "SceneDigest.h"
#include "WorkBudget.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace phongd {
namespace {

TEST(HelperThreads, FewOrSmallPiecesGetNoHelpers) {
    EXPECT_EQ(helpersFor(100 * 1024, 3), 0u) << "below 256 KiB";
    EXPECT_EQ(helpersFor(100 * 1024 * 1024, 1), 0u) << "one piece";
    // Large: as many as the cores idle now (none on a busy machine), one fewer than the pieces, three at most.
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    EXPECT_LE(helpersFor(100 * 1024 * 1024, 2), std::min(cores - 1, 1u));
    EXPECT_LE(helpersFor(100 * 1024 * 1024, 100), std::min(cores - 1, 3u));
}

TEST(HelperThreads, EveryPieceIsDoneOnce) {
    constexpr std::size_t kPieces = 5000;
    std::vector<std::atomic<int>> done(kPieces);
    for (unsigned helpers : {0u, 1u, 3u}) {
        for (auto& count : done) count = 0;
        shareWork(kPieces, helpers, [&](std::size_t k) { ++done[k]; });
        for (std::size_t k = 0; k < kPieces; ++k) ASSERT_EQ(done[k], 1) << "piece " << k << ", " << helpers << " helpers";
    }
}

// Started only on idle cores, looked for before the caller's first pieces:
// however many start (none on a busy machine), every piece is done once, and
// a failure is thrown to the caller once every helper has stopped.
TEST(HelperThreads, OnIdleCoresEveryPieceIsDoneOnceAndAFailureIsThrown) {
    constexpr std::size_t kPieces = 2000;
    std::vector<std::atomic<int>> done(kPieces);
    for (unsigned helpers : {0u, 1u, 3u}) {
        for (auto& count : done) count = 0;
        shareWorkOnIdleCores(kPieces, helpers, [&](std::size_t k) {
            ++done[k];
            std::this_thread::sleep_for(std::chrono::microseconds(20));  // so that a helper started late finds work
        });
        for (std::size_t k = 0; k < kPieces; ++k) ASSERT_EQ(done[k], 1) << "piece " << k << ", " << helpers << " helpers";
    }
    std::atomic<int> running{0};
    auto failing = [&](std::size_t k) {
        ++running;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --running;
        if (k == 5) throw std::runtime_error("piece 5");
    };
    EXPECT_THROW(shareWorkOnIdleCores(1000, 3, failing), std::runtime_error);
    EXPECT_EQ(running, 0) << "a helper was still at work when the failure was thrown";
}

TEST(HelperThreads, AFailureStopsTheRestAndIsThrownOnceAllHaveStopped) {
    constexpr std::size_t kPieces = 1000;
    std::atomic<std::size_t> started{0};
    std::atomic<int> running{0};
    auto work = [&](std::size_t k) {
        ++started;
        if (k == 0) throw std::runtime_error("piece 0");
        ++running;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a helper's piece takes a while
        --running;
    };
    try {
        shareWork(kPieces, 1, work);
        FAIL() << "the failure was not thrown";
    } catch (const std::runtime_error& failure) {
        EXPECT_STREQ(failure.what(), "piece 0");
    }
    EXPECT_EQ(running, 0) << "a helper was still at work when the failure was thrown";
    // Whoever takes piece 0 fails at once: the others take at most the few
    // they began meanwhile (1 ms each), not the rest of the 1000.
    EXPECT_LT(started, kPieces / 2);
}

TEST(HelperThreads, AHelpersFailureIsThrownToTheCaller) {
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<bool> helperWorked{false};
    auto work = [&](std::size_t) {
        if (std::this_thread::get_id() != caller) {
            helperWorked = true;
            throw std::runtime_error("a helper's piece");
        }
        // The caller's pieces wait (bounded) for the helper to take one.
        for (int i = 0; i < 10000 && !helperWorked; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    };
    EXPECT_THROW(shareWork(100, 1, work), std::runtime_error);
    EXPECT_TRUE(helperWorked);
}

TEST(HelperThreads, TheCallersSpentBudgetIsThrown) {
    // A deadline already past: the caller's first check throws, the helper's share has no budget.
    WorkBudget budget(WorkBudget::Clock::now() - std::chrono::seconds(1), [] { return false; });
    WorkBudget::Scope scope(budget);
    EXPECT_THROW(shareWork(4, 1, [](std::size_t) { checkWorkBudget(WorkBudget::kStride); }), WorkBudgetSpent);
}

// The digests of a document's long arrays, taken by the threads that read
// them, a piece each: each is its own array's digest as CellDigest.h defines
// it (the SHA-256 of its blocks' SHA-256s), in the document's order, whoever
// read which piece; and the same as the plain cellsDigest of its cells.
TEST(HelperThreads, LargeArraysDigestsAreEachTheirOwn) {
    std::string text = "{";
    for (int array = 0; array < 5; ++array) {
        text += (array ? ", \"a" : "\"a") + std::to_string(array) + "\": [";
        for (int i = 0; i < 20000; ++i) {
            // Array 4: integers in its first block, floats after, so its first
            // piece's cells become floats after it was read (and hashed).
            const bool integer = array == 4 && i < 9000;
            text += (i ? "," : "") + std::to_string(i * (array + 1)) + (integer ? "" : ".5");
        }
        text += "]";
    }
    text += "}";
    const CompactParse parsed = parseCompactJson(text);
    ASSERT_TRUE(parsed.document);
    ASSERT_EQ(parsed.document->packed.size(), 5u);
    const std::vector<Sha256Bytes> digests = packedDigests(*parsed.document);
    ASSERT_EQ(digests.size(), 5u);
    for (std::size_t i = 0; i < digests.size(); ++i) {
        const std::vector<std::uint32_t>& cells = parsed.document->packed[i].cells;
        ASSERT_EQ(cells.size(), 20000u);
        EXPECT_FALSE(parsed.document->packed[i].asIndices);
        std::string blocks;  // each block's raw SHA-256, in order
        for (std::size_t first = 0; first < cells.size(); first += kDigestBlockCells) {
            const std::size_t size = std::min(kDigestBlockCells, cells.size() - first);
            const std::string hex = sha256Hex(std::string_view(reinterpret_cast<const char*>(cells.data() + first), 4 * size));
            for (std::size_t k = 0; k < hex.size(); k += 2) blocks += char(std::stoi(hex.substr(k, 2), nullptr, 16));
        }
        std::string hex;
        for (unsigned char byte : digests[i]) {
            hex += "0123456789abcdef"[byte >> 4];
            hex += "0123456789abcdef"[byte & 15];
        }
        EXPECT_EQ(hex, sha256Hex(blocks)) << "array " << i;
        EXPECT_EQ(digests[i], cellsDigest(cells.data(), cells.size())) << "array " << i;
    }
}

}  // namespace
}  // namespace phongd

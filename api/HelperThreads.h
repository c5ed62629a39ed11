#pragma once
// Work of one request shared with a few helper threads, where it is large
// enough to pay for them: the reading and the hashing of an inline mesh's
// long arrays, each array by one thread, so that the result is the same
// whoever did it.
#include <cstddef>
#include <functional>

namespace phongd {

// The most helpers worth starting for `items` pieces of work of `bytes`
// together: none below 256 KiB (a thread costs more than it saves) or for one
// piece, else one for each other core this process may run on, at most three
// and one fewer than the pieces.
unsigned helpersFor(std::size_t bytes, std::size_t items);

// work(k) for every k in [0, count), each once, on this thread and on
// `helpers` more, each taking the next k not taken yet. The helpers have no
// work budget (WorkBudget.h, a thread's own): this thread's share checks it.
// Where a work(k) throws, no k not yet taken is started; the first exception
// is thrown here once every helper has stopped. A helper that cannot be
// started leaves its share to the others.
void shareWork(std::size_t count, unsigned helpers, const std::function<void(std::size_t)>& work);

// The same, with each of the `helpers` started only on a core that is idle
// (no thread the kernel has runnable waits for it): looked at before each of
// this thread's first few pieces, not once. On a busy machine a helper
// waiting for a core would keep this thread waiting at the end for the piece
// it took; but a thread runnable when the work begins has often stopped by
// the end of the first piece: a client on the same machine, between writing
// the last of its request and waiting for the answer.
void shareWorkOnIdleCores(std::size_t count, unsigned helpers, const std::function<void(std::size_t)>& work);

}  // namespace phongd

#pragma once
// A FIFO on a growable ring buffer: after warm-up, pushing and popping allocate nothing. The
// capacity stays a power of two, so wrapping around is a mask, not a division.
#include <cstddef>
#include <utility>
#include <vector>

namespace scc::runtime {

template <typename T>
class RingQueue {
 public:
  RingQueue() : items_(16) {}

  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] std::size_t size() const { return size_; }

  // Inline: the queue of a level is pushed once per event (the counter loop's every loop);
  // growing is the rare, out-of-line part.
  [[gnu::always_inline]] void push(T&& item) {
    if (size_ == items_.size()) [[unlikely]]
      grow();
    items_[(head_ + size_) & mask()] = std::move(item);
    ++size_;
  }

  // Puts `item` before every item queued (a queue handing its items back to another).
  void pushFront(T&& item) {
    if (size_ == items_.size()) grow();
    head_ = (head_ + items_.size() - 1) & mask();
    items_[head_] = std::move(item);
    ++size_;
  }

  [[gnu::always_inline]] T pop() {
    T item = std::move(items_[head_]);
    head_ = (head_ + 1) & mask();
    --size_;
    return item;
  }

 private:
  [[nodiscard]] std::size_t mask() const { return items_.size() - 1; }

  [[gnu::noinline]] void grow() {
    std::vector<T> bigger(items_.size() * 2);
    for (std::size_t i = 0; i < size_; ++i)
      bigger[i] = std::move(items_[(head_ + i) & mask()]);
    items_ = std::move(bigger);
    head_ = 0;
  }

  std::vector<T> items_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace scc::runtime

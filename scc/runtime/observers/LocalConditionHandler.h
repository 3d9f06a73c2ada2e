#pragma once
// The condition handler (paper 3.3.3.1, Box 1): installs a state's conditions on the observers,
// keeps the truth of each literal from the change messages the observers send, and fires the
// event when a term becomes true. Conditions are removed when their state is left; the handler
// keeps the history of past conditions for introspection.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scc/runtime/Statechart.h"
#include "scc/runtime/observers/ObserverBase.h"

namespace scc::runtime {

class LocalConditionHandler : public ConditionService, public DatafieldSource {
 public:
  LocalConditionHandler();
  ~LocalConditionHandler() override;
  LocalConditionHandler(const LocalConditionHandler&) = delete;
  LocalConditionHandler& operator=(const LocalConditionHandler&) = delete;

  void addObserver(std::shared_ptr<ObserverBase> observer);
  [[nodiscard]] ObserverBase* observer(const std::string& name) const;

  // ConditionService
  std::uint64_t install(const ConditionSpec& spec, const ConditionOwner& owner,
                        std::function<void()> fire, std::string& error) override;
  void remove(std::uint64_t handle) override;
  // DatafieldSource: "Observer.channel.datafield"
  [[nodiscard]] std::optional<Value> read(std::string_view datafield) const override;

  struct Record {
    std::uint64_t id;
    std::string state;
    std::string expression;
    double installedAt;  // seconds since the handler started
    double firedAt = -1;
    double removedAt = -1;
  };
  [[nodiscard]] std::vector<Record> history() const;
  // Literal truth changes received from the observers (only changes travel).
  [[nodiscard]] std::uint64_t messages() const { return messages_.load(); }
  [[nodiscard]] std::size_t active() const;

  // What a condition is while it is installed: fixed at its install.
  struct ConditionShape {
    std::string state;  // the path of the state that installed it
    std::string expression;
    model::ConditionTerm term;
    std::vector<std::vector<Value>> args;  // each literal's, as installed ($parameters resolved)
  };
  // A condition now, for a live view (scc run --monitor): each literal's truth and the term's.
  struct ConditionView {
    std::uint64_t id = 0;
    std::shared_ptr<const ConditionShape> shape;
    std::vector<bool> truths;  // each literal's (at the removal, for a removed one)
    bool value = false;        // the term's
    std::uint32_t fired = 0;   // how often it fired (on becoming true)
    double installedAt = 0;    // seconds since the handler started, as in Record
    double firedAt = -1;       // the last time it fired; -1: never
    double removedAt = -1;     // -1: still installed
  };
  struct ConditionsView {
    double now = 0;                        // seconds since the handler started
    std::vector<ConditionView> installed;  // in the order they were installed
    std::vector<ConditionView> removed;    // the last kKeptRemoved removed, oldest first
  };
  static constexpr std::size_t kKeptRemoved = 16;
  // A copy taken under the handler's lock: a shared shape and the truths, nothing evaluated.
  // A condition whose literals are still being installed is not in it yet.
  [[nodiscard]] ConditionsView view() const;

 private:
  struct Installed {
    model::ConditionTerm term;
    std::vector<bool> truths;
    bool value = false;
    std::function<void()> fire;
    std::vector<std::pair<ObserverBase*, std::uint64_t>> literals;
    std::size_t record = 0;
    std::uint32_t fired = 0;
    std::shared_ptr<const ConditionShape> shape;  // set once every literal is installed
  };
  [[nodiscard]] ConditionView viewOf(std::uint64_t id, const Installed& c) const;
  void literalChanged(std::uint64_t id, std::size_t literal, bool truth);
  void dispatch(std::function<void()> f);
  void dispatcherLoop();
  [[nodiscard]] double now() const;

  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<ObserverBase>> observers_;
  std::map<std::uint64_t, Installed> installed_;
  std::vector<Record> history_;
  std::deque<ConditionView> removed_;  // the newest kKeptRemoved
  std::uint64_t nextId_ = 1;
  std::atomic<std::uint64_t> messages_{0};
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();

  // Events are fired from this thread, never from the sensor thread that publishes.
  std::mutex queueMutex_;
  std::condition_variable queueChanged_;
  std::deque<std::function<void()>> queue_;
  bool stopping_ = false;
  std::thread dispatcher_;
};

}  // namespace scc::runtime

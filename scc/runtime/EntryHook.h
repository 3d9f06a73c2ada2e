#pragma once
// Called before a state is entered (scc run --break): the hook may hold the entering thread
// until a person says go on. release() lets every held and later entry through at once; the
// chart calls it when it is stopped, before it takes the locks that a held entry keeps.
namespace scc::runtime {

class Instance;

class EntryHook {
 public:
  virtual ~EntryHook() = default;
  // `i`'s inputs for this entry are in i.nextInputs (not yet swapped in).
  virtual void beforeEnter(const Instance& i) = 0;
  virtual void release() = 0;
};

}  // namespace scc::runtime

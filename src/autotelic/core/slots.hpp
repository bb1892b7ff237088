#pragma once
// Room for a few values on the stack, left unmade until each is set: a std::array of a type with default
// member initialisers would make every one of them on each call, though most calls set only a few.

namespace autotelic::core {

/// N slots of a trivially copyable T; read only a slot that was set.
template <class T, int N>
class Slots {
 public:
  T& set(int i, const T& value) {
    slots_[i].value = value;  // a trivial assignment makes this the union's member
    return slots_[i].value;
  }
  T& operator[](int i) { return slots_[i].value; }
  const T& operator[](int i) const { return slots_[i].value; }

 private:
  union Slot {
    Slot() {}
    T value;
  };
  Slot slots_[N];
};

}  // namespace autotelic::core

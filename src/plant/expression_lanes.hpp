#pragma once
// One expression slot of K lanes (e.g. joint i's disturbance in every episode of a lockstep batch)
// evaluated lanes wide: the lanes whose compiled muParser bytecode has the same shape (the same
// opcodes, argument counts, callbacks and jumps; constants and variable addresses may differ) run
// one pass over the opcodes, each opcode over the lanes, in exactly the form muParser 2.3.3's
// ParserBase::ParseCmdCodeBulk computes it (cmVARMUL as *var * data + data2, cmPOW through
// std::pow, a function through the lane's own callback), so that every lane's value is bitwise
// what its own Expression::eval() gives. A shape it does not run (string or bulk functions,
// assignments, an unknown opcode) and a ternary whose lanes branch apart fall back to the lanes'
// own eval(), with the same bits.
//
// Real-time: after construction eval() never allocates, locks, throws or prints.
#include <cstdint>
#include <vector>

#include "mrm/plant/expression.hpp"

namespace mrm::detail {

class ExpressionLanes {
 public:
  // One expression per lane, nullptr for a lane that has none in this slot. The expressions, their
  // variables and parsers must outlive this object and stay where they are.
  explicit ExpressionLanes(const std::vector<const Expression*>& lanes);

  // out[l] = lanes[l]->eval() for every lane l with want[l] != 0 (and an expression); the other
  // lanes' out is left or overwritten with their own value (pure: no lane sees another's).
  void eval(const unsigned char* want, double* out) const noexcept;

  int lanes() const noexcept { return lanes_; }
  // How many groups of one shape, and how many of them run lanes wide (tests, diagnostics).
  int groups() const noexcept { return static_cast<int>(groups_.size()); }
  int wide_groups() const noexcept;

  // A deliberate fault for tests: lanes wide, the group's first two lanes' results are exchanged.
  void mix_lanes_for_tests(bool on) noexcept { mix_for_tests_ = on; }

 private:
  // One opcode of a group's shape: the same for its lanes.
  struct Op {
    int cmd = 0;
    int argc = 0;
    int offset = 0;           // cmIF, cmELSE: the jump
    void (*fun)() = nullptr;  // muParser's generic_callable_type: its erased function, user data
    void* user = nullptr;
    bool pure = false;  // a function muParser may fold: equal argument bits give equal values
    int token = 0;      // the bytecode token's index
  };
  struct Group {
    std::vector<int> lane;                // the group's lanes, m of them
    std::vector<const Expression*> expr;  // theirs
    bool wide = false;                    // false: each lane's own eval()
    std::vector<Op> ops;                  // the bytecode without its cmEND
    std::vector<const double*> ptr;       // [token * m + j]: the variable a token reads
    std::vector<double> data, data2;      // [token * m + j]: a token's constants
    mutable std::vector<double> stack;    // [depth * m + j], depth 0 unused (as muParser's)
    mutable std::vector<double> args;     // a function of a variable count's arguments, one lane
    int depth = 0;
  };
  bool eval_wide(const Group& g) const noexcept;  // false: the lanes branched apart

  int lanes_ = 0;
  std::vector<Group> groups_;
  std::vector<int> group_of_;  // per lane: its group, or -1
  mutable std::vector<unsigned char> group_wanted_;
  bool mix_for_tests_ = false;
};

}  // namespace mrm::detail

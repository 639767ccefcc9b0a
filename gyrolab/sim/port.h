#pragma once
// Typed port handles. Block::DeclareInputPort returns an InputPort, DeclareOutputPort an
// OutputPort: the port's index in its block and its size, plus the block that declared it. A
// block keeps its handles as members, set once in its constructor, and reaches its ports only
// through them (`c.input(w_ib_c_in_)`, `c.scalar_input(theta_in_)`, `out[y_out_]`,
// `out.scalar(theta_out_)`): there is no integer overload, and a handle can only be made by
// Declare…Port, so literal port indices cannot come back. Reading or writing through another
// block's handle, or a scalar access to a vector port, fails a GYROLAB_ASSERT in debug builds.
//
// Wiring does not use handles: DiagramBuilder connects ports by name ("gimbal", "theta").
namespace gyrolab::sim {

class System;
class Block;

class InputPort {
 public:
  // An invalid handle (no owner), until assigned from DeclareInputPort.
  InputPort() = default;
  int index() const { return index_; }
  int size() const { return size_; }
  // The block that declared the port.
  const System* owner() const { return owner_; }

 private:
  friend class Block;
  InputPort(const System* owner, int index, int size) : owner_(owner), index_(index), size_(size) {}

  const System* owner_ = nullptr;
  int index_ = -1;
  int size_ = 0;
};

class OutputPort {
 public:
  // An invalid handle (no owner), until assigned from DeclareOutputPort.
  OutputPort() = default;
  int index() const { return index_; }
  int size() const { return size_; }
  // The block that declared the port.
  const System* owner() const { return owner_; }

 private:
  friend class Block;
  OutputPort(const System* owner, int index, int size)
      : owner_(owner), index_(index), size_(size) {}

  const System* owner_ = nullptr;
  int index_ = -1;
  int size_ = 0;
};

}  // namespace gyrolab::sim

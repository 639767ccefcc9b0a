#include "gyrolab/sim/port.h"

#include <span>
#include <type_traits>

#include <gtest/gtest.h>

#include "gyrolab/sim/block.h"

namespace gyrolab::sim {
namespace {

// A block reaches its ports only through the handles Declare…Port returned: no integer
// overload of the accessors, and no handle made from an integer.
template <class Port>
concept ReadsAnInputWith = requires(const BlockContext& c, Port p) {
  c.input(p);
};
template <class Port>
concept ReadsAScalarInputWith = requires(const BlockContext& c, Port p) {
  c.scalar_input(p);
};
template <class Port>
concept WritesAnOutputWith = requires(const BlockOutputs& out, Port p) {
  out[p];
};
template <class Port>
concept WritesAScalarOutputWith = requires(const BlockOutputs& out, Port p) {
  out.scalar(p);
};

static_assert(ReadsAnInputWith<InputPort> && ReadsAScalarInputWith<InputPort>);
static_assert(WritesAnOutputWith<OutputPort> && WritesAScalarOutputWith<OutputPort>);
static_assert(!ReadsAnInputWith<int> && !ReadsAScalarInputWith<int>);
static_assert(!WritesAnOutputWith<int> && !WritesAScalarOutputWith<int>);
static_assert(!ReadsAnInputWith<OutputPort> && !WritesAnOutputWith<InputPort>);
static_assert(!std::is_constructible_v<InputPort, int> &&
              !std::is_constructible_v<OutputPort, int>);
static_assert(!std::is_constructible_v<InputPort, const System*, int, int>);

class TwoPorts final : public Block {
 public:
  explicit TwoPorts(std::string name) : Block(std::move(name)) {
    rate_in_ = DeclareInputPort("rate", 3, /*feedthrough=*/false);
    scale_in_ = DeclareInputPort("scale");
    angle_out_ = DeclareOutputPort("angle");
    vector_out_ = DeclareOutputPort("vector", 3);
  }
  void CalcOutputs(const BlockContext& c, const BlockOutputs& out) const override {
    const auto w = c.input(rate_in_);
    out.scalar(angle_out_) = c.scalar_input(scale_in_) * w[0];
    for (std::size_t i = 0; i < 3; ++i) out[vector_out_][i] = w[i];
  }

  InputPort rate_in_, scale_in_;
  OutputPort angle_out_, vector_out_;
};

TEST(PortHandle, CarriesTheIndexSizeAndOwnerOfItsDeclaration) {
  const TwoPorts block("b");
  EXPECT_EQ(block.rate_in_.index(), 0);
  EXPECT_EQ(block.rate_in_.size(), 3);
  EXPECT_EQ(block.scale_in_.index(), 1);
  EXPECT_EQ(block.scale_in_.size(), 1);
  EXPECT_EQ(block.vector_out_.index(), 1);
  EXPECT_EQ(block.vector_out_.size(), 3);
  EXPECT_EQ(block.rate_in_.owner(), &block);
  EXPECT_EQ(InputPort().owner(), nullptr);
  EXPECT_EQ(block.input_ports()[1].name, "scale");
}

TEST(PortHandle, ReadsAndWritesTheSignalsAtItsOffsets) {
  const TwoPorts block("b");
  // Signals: [rate (3) | scale | angle | vector (3)].
  double signals[8] = {2.0, 3.0, 4.0, 10.0, 0, 0, 0, 0};
  const int input_offsets[2] = {0, 3};
  const int output_offsets[2] = {4, 5};
  const BlockContext c(&block, 0.0, 0, nullptr, nullptr, signals, input_offsets);
  block.CalcOutputs(c, BlockOutputs(&block, signals, output_offsets));
  EXPECT_EQ(signals[4], 20.0);
  EXPECT_EQ(signals[5], 2.0);
  EXPECT_EQ(signals[7], 4.0);
}

#ifndef NDEBUG
TEST(PortHandleDeathTest, ReadingThroughAnotherBlocksHandleFailsAnAssertion) {
  const TwoPorts a("a"), b("b");
  double signals[8] = {};
  const int offsets[2] = {0, 3};
  const BlockContext c(&a, 0.0, 0, nullptr, nullptr, signals, offsets);
  EXPECT_DEATH(c.input(b.rate_in_), "");
  EXPECT_DEATH(c.scalar_input(a.rate_in_), "");  // scalar access to a vector port
}
#endif

}  // namespace
}  // namespace gyrolab::sim

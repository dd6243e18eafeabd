// The binary reader of body files and checkpoints refuses shapes a corrupt file declares.
#include "core/base/binary_io.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

using ::testing::HasSubstr;

std::string Shape(uint64_t rows, uint64_t cols) {
  BinaryWriter out;
  out.WriteU64(rows);
  out.WriteU64(cols);
  return out.bytes();
}

TEST(BinaryReader, MatricesRoundTripIncludingEmptyOnes) {
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  BinaryWriter out;
  out.WriteMatrix(m);
  out.WriteMatrix(Eigen::MatrixXd(0, 12));
  out.WriteMatrix(Eigen::MatrixXd(30000, 0));
  const std::string bytes = out.bytes();
  BinaryReader in(bytes);
  Eigen::MatrixXd a, b, c;
  ASSERT_TRUE(in.ReadMatrix("a", &a).ok());
  ASSERT_TRUE(in.ReadMatrix("b", &b).ok());
  ASSERT_TRUE(in.ReadMatrix("c", &c).ok());
  EXPECT_EQ(a, m);
  EXPECT_EQ(b.rows(), 0);
  EXPECT_EQ(b.cols(), 12);
  EXPECT_EQ(c.rows(), 30000);
  EXPECT_EQ(c.cols(), 0);
  EXPECT_EQ(in.remaining(), 0u);
}

// Found by the checkpoint fuzzer: a 0 × 2⁶⁰ matrix has no bytes to check against, and
// the allFinite check that followed looped over its 2⁶⁰ empty columns.
TEST(BinaryReader, RefusesAnEmptyMatrixWithAnImplausibleDimension) {
  const uint64_t huge = uint64_t{1} << 60;
  for (const std::string& bytes :
       {Shape(0, huge), Shape(huge, 0),
        Shape(0, BinaryReader::kMaxEmptyMatrixDimension + 1)}) {
    BinaryReader in(bytes);
    Eigen::MatrixXd m;
    const Status status = in.ReadMatrix("controller.w", &m);
    ASSERT_FALSE(status.ok());
    EXPECT_THAT(status.message(), HasSubstr("corrupt matrix 'controller.w'"));
  }
  const std::string largest = Shape(0, BinaryReader::kMaxEmptyMatrixDimension);
  BinaryReader in(largest);
  Eigen::MatrixXi m;
  EXPECT_TRUE(in.ReadIntMatrix("edge", &m).ok());
}

TEST(BinaryReader, RefusesAMatrixLargerThanTheBytesLeft) {
  const std::string bytes = Shape(4, 4) + std::string(8 * 15, '\0');
  BinaryReader in(bytes);
  Eigen::MatrixXd m;
  EXPECT_THAT(in.ReadMatrix("modes", &m).message(), HasSubstr("truncated or corrupt matrix"));
}

}  // namespace
}  // namespace deformplan

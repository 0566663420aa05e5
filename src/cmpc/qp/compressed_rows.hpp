#pragma once
// A constraint matrix C of the QP form of qp_types.hpp (lb <= C U <= ub) in compressed-row form,
// for constraint rows with few nonzeros (the MPC's friction-cone rows, eqs. 22-24, touch 1-2
// forces each). The condenser writes the MPC's rows straight into it (src/cmpc/mpc/condense.hpp);
// the dual active-set solvers convert a dense C with assign(), the one dense-to-compressed
// conversion of the project, and then cost O(nnz) per product C U instead of O(mn).
//
// Storage has a fixed capacity chosen at construction: nothing allocates afterwards.
#include <Eigen/Core>
#include <vector>

namespace cmpc {

/// A constraint matrix in compressed-row form (rows x cols). Row i's nonzeros are
/// value[row_start[i] .. row_start[i+1]) in columns col[...], columns ascending within a row.
struct CompressedRowsView {
  int rows = 0;
  int cols = 0;
  const int* row_start = nullptr;  ///< rows + 1 offsets
  const int* col = nullptr;        ///< column of each nonzero
  const double* value = nullptr;   ///< value of each nonzero
};

/// Owning compressed-row storage with a fixed capacity (no allocation after construction).
class CompressedRows {
 public:
  CompressedRows(int max_rows, int max_nonzeros);
  /// Keeps the nonzeros of the dense C (m x n); false (and empty) when above capacity.
  bool assign(const Eigen::Ref<const Eigen::MatrixXd>& C);
  /// Clears, then appends rows one at a time: begin_row(), add(col, value)..., (columns ascending).
  void clear(int cols);
  void begin_row();
  void add(int col, double value);
  CompressedRowsView view() const { return {rows_, cols_, row_start_.data(), col_.data(), value_.data()}; }
  /// The first `rows` rows restricted to columns < cols (the caller guarantees that the rows'
  /// nonzeros lie there, e.g. a leading block of a block-diagonal C).
  CompressedRowsView head(int rows, int cols) const { return {rows, cols, row_start_.data(), col_.data(), value_.data()}; }
  int rows() const { return rows_; }

 private:
  int rows_ = 0, cols_ = 0;
  std::vector<int> row_start_, col_;
  std::vector<double> value_;
};

}  // namespace cmpc

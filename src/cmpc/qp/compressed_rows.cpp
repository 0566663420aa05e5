#include "cmpc/qp/compressed_rows.hpp"

#include <algorithm>

namespace cmpc {

CompressedRows::CompressedRows(int max_rows, int max_nonzeros)
    : row_start_(static_cast<std::size_t>(std::max(0, max_rows)) + 1, 0),
      col_(static_cast<std::size_t>(std::max(0, max_nonzeros))),
      value_(static_cast<std::size_t>(std::max(0, max_nonzeros))) {}

bool CompressedRows::assign(const Eigen::Ref<const Eigen::MatrixXd>& C) {
  const int m = static_cast<int>(C.rows()), n = static_cast<int>(C.cols());
  rows_ = cols_ = 0;
  row_start_[0] = 0;
  if (m + 1 > static_cast<int>(row_start_.size())) return false;
  // count per row (column-major pass), then fill column by column: columns ascend within a row
  std::fill_n(row_start_.begin(), m + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) row_start_[i + 1] += C(i, j) != 0.0;
  for (int i = 0; i < m; ++i) row_start_[i + 1] += row_start_[i];
  if (row_start_[m] > static_cast<int>(col_.size())) {
    row_start_[m] = 0;
    return false;
  }
  // fill column by column with row_start_[i] as row i's cursor, then shift the offsets back
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i)
      if (C(i, j) != 0.0) {
        const int at = row_start_[i]++;
        col_[at] = j;
        value_[at] = C(i, j);
      }
  for (int i = m; i > 0; --i) row_start_[i] = row_start_[i - 1];
  row_start_[0] = 0;
  rows_ = m;
  cols_ = n;
  return true;
}

void CompressedRows::clear(int cols) {
  rows_ = 0;
  cols_ = cols;
  row_start_[0] = 0;
}

void CompressedRows::begin_row() {
  row_start_[rows_ + 1] = row_start_[rows_];
  ++rows_;
}

void CompressedRows::add(int col, double value) {
  const int at = row_start_[rows_]++;
  col_[at] = col;
  value_[at] = value;
}

}  // namespace cmpc

#pragma once
// One pass over a sparse matrix's nonzeros in its emitter's order: counting them, recording their
// (row, column), or writing their values. The OCP's Jacobian emitter (the transition rows and
// every constraint term) runs all three passes through this one writer, so the structure Ipopt is
// given and the values it later receives can never disagree.

namespace concord::solver {

class TripletWriter {
 public:
  /// Counts the nonzeros (count()).
  static TripletWriter counting() { return TripletWriter(nullptr, nullptr, nullptr); }
  /// Records each nonzero's row and column (arrays of the final count).
  static TripletWriter structure(int* rows, int* cols) {
    return TripletWriter(rows, cols, nullptr);
  }
  /// Writes each nonzero's value (an array of the final count).
  static TripletWriter values(double* values) { return TripletWriter(nullptr, nullptr, values); }

  void add(int row, int col, double value) {
    if (rows_ != nullptr) {
      rows_[n_] = row;
      cols_[n_] = col;
    } else if (values_ != nullptr) {
      values_[n_] = value;
    }
    ++n_;
  }
  int count() const { return n_; }

 private:
  TripletWriter(int* rows, int* cols, double* values) : rows_(rows), cols_(cols), values_(values) {}
  int* rows_;
  int* cols_;
  double* values_;
  int n_ = 0;
};

}  // namespace concord::solver

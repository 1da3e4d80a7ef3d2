// Shared assertions for the quatframe tests.
#pragma once

#include <gtest/gtest.h>

#include <quatframe/quatframe.hpp>

namespace qf_test {

template <typename T>
::testing::AssertionResult near_quat(const quatframe::Quaternion<T>& got, const quatframe::Quaternion<T>& want,
                                     double tol) {
  const auto d = (got.wxyz() - want.wxyz()).cwiseAbs().maxCoeff();
  if (static_cast<double>(d) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got (" << got.w() << ", " << got.x() << ", " << got.y() << ", " << got.z()
                                       << "), want (" << want.w() << ", " << want.x() << ", " << want.y() << ", "
                                       << want.z() << "), max diff " << d;
}

template <typename A, typename B>
::testing::AssertionResult near_mat(const Eigen::MatrixBase<A>& got, const Eigen::MatrixBase<B>& want, double tol) {
  const auto d = (got - want).cwiseAbs().maxCoeff();
  if (static_cast<double>(d) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got\n" << got << "\nwant\n" << want << "\nmax diff " << d;
}

/// Same rotation: q or −q.
template <typename T>
::testing::AssertionResult same_rotation(const quatframe::Quaternion<T>& got, const quatframe::Quaternion<T>& want,
                                         double tol) {
  if (near_quat(got, want, tol) || near_quat(got, -want, tol)) return ::testing::AssertionSuccess();
  return near_quat(got, want, tol);
}

/// The ErrorCode of the quatframe::Error that f throws; a test failure if it throws none.
template <typename F>
quatframe::ErrorCode code_of(F&& f) {
  try {
    f();
  } catch (const quatframe::Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "did not throw";
  return quatframe::ErrorCode::bad_file;
}

}  // namespace qf_test

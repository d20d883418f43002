// rbhd — the chapter's Section 2 example (eqs. 10–11): a point particle of mass m in the plane,
// q = (x, y), inside four plastic frictionless walls
//   a_1 = −y + 1,  a_2 = −2x + y + 3,  a_3 = y + 1,  a_4 = 2x − y + 3,
// with input force u = (u_x, u_y) and no gravity.
#pragma once

#include "rbhd/model/polyhedral.hpp"

namespace rbhd {

template <class S> PolyhedralModel<S> chapter_example(const S& m = S(1)) {
  ConstraintSet K;
  for (const char* name : {"1", "2", "3", "4"}) K.add_normal(name);
  Mat<S> M = m * Mat<S>::Identity(2, 2);
  Mat<S> C(4, 2);
  C << S(0), S(-1),  //
      S(-2), S(1),   //
      S(0), S(1),    //
      S(2), S(-1);
  Vec<S> d(4);
  d << S(1), S(3), S(1), S(3);
  return PolyhedralModel<S>(K, M, C, d);
}

}  // namespace rbhd

/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: choose a template instance of a style's inner loop once, at init.

   A loop is a member-function template over N on/off switches (friction,
   plasticity, 2D/3D, ...). ice_dispatch<N>(bits, pick) returns
   pick(std::integral_constant<int, I>{}) for I = bits, from a table built at
   compile time over all 2^N instances: the switches are read once, not per
   pair (docs/design.md, "Choosing the code path once"). Bit k of I is the
   k-th switch counted from the last: ice_bit<k>(I).

     evalfn = ice_dispatch<4>(friction * 8 + plastic * 4 + rolling * 2 + bonds, [](auto I) {
       constexpr int b = decltype(I)::value;
       return &PairIceContact::eval<ice_bit<3>(b), ice_bit<2>(b), ice_bit<1>(b), ice_bit<0>(b)>;
     });
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_DISPATCH_H
#define ICEDEM_ICE_DISPATCH_H

#include <type_traits>
#include <utility>

namespace LAMMPS_NS {

template <int K> constexpr int ice_bit(int bits) { return (bits >> K) & 1; }

namespace ice_dispatch_detail {
template <class Pick, int... I> auto table(Pick pick, std::integer_sequence<int, I...>)
{
  using Fn = decltype(pick(std::integral_constant<int, 0>{}));
  static const Fn entries[] = {pick(std::integral_constant<int, I>{})...};
  return entries;
}
}    // namespace ice_dispatch_detail

template <int N, class Pick> auto ice_dispatch(int bits, Pick pick)
{
  return ice_dispatch_detail::table(pick, std::make_integer_sequence<int, (1 << N)>{})[bits];
}

}    // namespace LAMMPS_NS

#endif

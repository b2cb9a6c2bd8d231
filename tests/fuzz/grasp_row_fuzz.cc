// libFuzzer harness of the grasp database's row decoder (grasp::DecodeGraspRow): any column values
// either decode or throw core::InputError; nothing else escapes, nothing crashes.
//
// Input layout (tests/fuzz/corpus/grasp_row/ holds rows of a generated database in it): five blobs,
// each a 2-byte little-endian length and that many bytes (a length beyond the end takes what is
// left) in the order x_oe, q_pre, q_gr, q_gr_distal, hull; then a length-prefixed block of
// 8-byte scalars: face, candidate, preshape, force_closure, rank, n_primitives, n_planes (int64),
// u, v, roll, standoff, epsilon, volume, torque_scale (double), missing ones 0; then the contacts
// text to the end.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/error.h"
#include "grasp/grasp_database.h"

namespace {

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  std::string Field() {
    size_t n = 0;
    if (pos_ < size_) n = data_[pos_++];
    if (pos_ < size_) n |= size_t(data_[pos_++]) << 8;
    n = std::min(n, size_ - pos_);
    std::string out(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return out;
  }
  std::string Rest() {
    std::string out(reinterpret_cast<const char*>(data_ + pos_), size_ - pos_);
    pos_ = size_;
    return out;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

template <typename T>
T Scalar(const std::string& block, int i) {
  T x{};
  if (block.size() >= size_t(i + 1) * 8) std::memcpy(&x, block.data() + 8 * i, sizeof(T));
  return x;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in(data, size);
  wg::grasp::GraspRow row;
  row.id = 1;
  row.object = "box";
  row.x_oe = in.Field();
  row.q_pre = in.Field();
  row.q_gr = in.Field();
  row.q_gr_distal = in.Field();
  row.hull = in.Field();
  const std::string s = in.Field();
  row.face = Scalar<int64_t>(s, 0);
  row.candidate = Scalar<int64_t>(s, 1);
  row.preshape = Scalar<int64_t>(s, 2);
  row.force_closure = Scalar<int64_t>(s, 3);
  row.rank = Scalar<int64_t>(s, 4);
  row.n_primitives = Scalar<int64_t>(s, 5);
  row.n_planes = Scalar<int64_t>(s, 6);
  row.u = Scalar<double>(s, 7);
  row.v = Scalar<double>(s, 8);
  row.roll = Scalar<double>(s, 9);
  row.standoff = Scalar<double>(s, 10);
  row.epsilon = Scalar<double>(s, 11);
  row.volume = Scalar<double>(s, 12);
  row.torque_scale = Scalar<double>(s, 13);
  row.contacts = in.Rest();
  try {
    wg::grasp::DecodeGraspRow(row, "fuzz.sqlite");
  } catch (const wg::core::InputError&) {
  }
  return 0;
}

#include "grasp/grasp.h"

namespace wg::grasp {

const char* FaceName(int face) {
  static const char* kNames[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return face >= 0 && face < 6 ? kNames[face] : "?";
}

}  // namespace wg::grasp

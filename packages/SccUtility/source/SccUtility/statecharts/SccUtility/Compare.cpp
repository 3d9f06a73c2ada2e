#include "Compare.h"

namespace SccUtility {

void Compare::onEnter() {
  double a = in.geta();
  double b = in.getb();
  if (a < b) {
    emit<Less>();
  } else if (a > b) {
    emit<Greater>();
  } else {
    emit<Equal>();
  }
}

}  // namespace SccUtility

#include "fdi/estimators/airdata_fdi_quantity.hpp"

namespace fdi {

const char* airdata_quantity_name(AirdataQuantity q) {
  switch (q) {
    case AirdataQuantity::alpha: return "alpha";
    case AirdataQuantity::ps: return "ps";
    case AirdataQuantity::pt: return "pt";
    case AirdataQuantity::tt: return "tt";
  }
  return "?";
}

}  // namespace fdi

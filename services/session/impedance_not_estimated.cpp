#include "services/session/impedance_not_estimated.h"

namespace exo::services {

std::string notEstimatedText(const ImpedanceNotEstimated& why) {
    switch (why.code) {
        case NotEstimatedCode::None:
            return {};
        case NotEstimatedCode::FileMoved:
            return "the database file was removed or replaced";
        case NotEstimatedCode::NotCompleted:
            return "only completed sessions are fitted";
        case NotEstimatedCode::StoreFailed:
            return "the estimate could not be stored: " + why.detail;
    }
    return {};
}

}  // namespace exo::services

#include "snookie/controller.h"

#include <utility>

namespace snookie {
namespace {

class FunctionController : public Controller {
 public:
  explicit FunctionController(std::function<std::vector<double>(const ControllerInput&)> f)
      : f_(std::move(f)) {}
  std::vector<double> update(const ControllerInput& input) override { return f_(input); }

 private:
  std::function<std::vector<double>(const ControllerInput&)> f_;
};

}  // namespace

std::shared_ptr<Controller> make_controller(
    std::function<std::vector<double>(const ControllerInput&)> f) {
  return std::make_shared<FunctionController>(std::move(f));
}

}  // namespace snookie

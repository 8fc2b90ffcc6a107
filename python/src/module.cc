// snookie._snookie: the Python face of the C++ API (include/snookie), pybind11's only home.
// World and Simulation mirror their C++ classes; the state and the sensors are NumPy arrays
// that alias the simulation's own memory and keep it alive.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "api/access.h"
#include "avoidance_task.h"
#include "batch/generators.h"
#include "batch/sampling.h"
#include "io/run_files.h"
#include "snookie/snookie.h"
#include "world/field_spec.h"
#ifdef SNOOKIE_HAVE_RENDER
#include "render/backend.h"
#include "render/run_record.h"
#include "render/views.h"
#endif

namespace py = pybind11;

namespace snookie {
namespace {

using python::AvoidanceTask;
using python::HeldCommands;

// snookie.InputError, raised for every snookie::Error, with its location as attributes.
py::handle input_error_type;

// A value of an override as the YAML text `--set KEY=VALUE` would take.
std::string yaml_text(py::handle v) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    std::ostringstream s;
    s.precision(17);
    s << v.cast<double>();
    return s.str();
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string s = "[";
    for (py::handle item : v) s.append(s.size() > 1 ? ", " : "").append(yaml_text(item));
    return s + "]";
  }
  throw py::type_error(
      "an override's value must be a str, bool, int, float or a list of them; got " +
      py::str(py::type::of(v)).cast<std::string>());
}

std::vector<Override> overrides_of(const py::dict& d) {
  std::vector<Override> out;
  for (const auto& [k, v] : d) out.push_back({k.cast<std::string>(), yaml_text(v)});
  return out;
}

// A read-only 1-D array over `n` doubles at `data`, whose base is `owner`: the owner lives as
// long as the array does.
py::array_t<double> view(const double* data, py::ssize_t n, py::handle owner) {
  py::array_t<double> a({n}, {static_cast<py::ssize_t>(sizeof(double))}, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array_t<double> view(const Eigen::VectorXd& v, py::handle owner) {
  return view(v.data(), v.size(), owner);
}

py::array_t<double> copy(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// A list of equal-length rows as a 2-D array (rows × columns).
py::array_t<double> matrix(const std::vector<std::vector<double>>& rows) {
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size());
  const py::ssize_t m = n == 0 ? 0 : static_cast<py::ssize_t>(rows[0].size());
  py::array_t<double> a({n, m});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t j = 0; j < m; ++j) w(i, j) = rows[i][j];
  return a;
}

// A Python callable as the simulation's controller (the slow path: the GIL at every tick).
std::shared_ptr<Controller> python_controller(py::function f) {
  auto held = std::make_shared<py::function>(std::move(f));
  auto c = make_controller([held](const ControllerInput& in) {
    py::gil_scoped_acquire gil;
    py::object out = (*held)(in);
    return out.cast<std::vector<double>>();
  });
  // The callable is released with the GIL held, whoever drops the last reference.
  return std::shared_ptr<Controller>(c.get(), [c, held](Controller*) mutable {
    py::gil_scoped_acquire gil;
    held.reset();
    c.reset();
  });
}

Simulation make_simulation(const World& world, std::optional<double> duration,
                           std::optional<double> dt, std::optional<bool> stop_on_contact,
                           std::optional<std::string> sensor_integrator,
                           std::optional<double> record_interval,
                           std::optional<SetPoints> set_points, std::optional<bool> avoidance,
                           std::optional<double> control_rate, py::object ctl) {
  SimulationOptions o;
  o.duration = duration;
  o.dt = dt;
  o.stop_on_contact = stop_on_contact;
  if (sensor_integrator) {
    if (*sensor_integrator == "fast") {
      o.sensor_integrator = SensorIntegrator::kFast;
    } else if (*sensor_integrator == "paper") {
      o.sensor_integrator = SensorIntegrator::kPaper;
    } else {
      throw Error("<options>", 0, 0, "sensor_integrator",
                  "expected fast or paper; got '" + *sensor_integrator + "'");
    }
  }
  o.record_interval = record_interval;
  o.mission.set_points = set_points;
  o.mission.avoidance = avoidance;
  o.mission.control_rate = control_rate;
  if (py::isinstance<HeldCommands>(ctl)) {
    o.controller = ctl.cast<std::shared_ptr<HeldCommands>>();
  } else if (!ctl.is_none()) {
    if (!PyCallable_Check(ctl.ptr()))
      throw py::type_error("controller: expected a callable or ThrusterCommands");
    o.controller = python_controller(ctl.cast<py::function>());
  }
  return Simulation(world, o);
}

// The recorded trajectory: the columns of trajectory.csv, each a NumPy array.
py::dict trajectory(const Simulation& s) {
  const model::Model& m = Access::model(s);
  const sim::Data& d = Access::data(s);
  const std::vector<io::TrajectoryColumn> columns = io::trajectory_columns(m);
  const py::ssize_t rows = static_cast<py::ssize_t>(d.trajectory.size());
  std::vector<py::array_t<double>> arrays;
  std::vector<double*> out;
  for (size_t c = 0; c < columns.size(); ++c) {
    arrays.emplace_back(rows);
    out.push_back(arrays.back().mutable_data());
  }
  std::vector<double> values;
  for (py::ssize_t r = 0; r < rows; ++r) {
    io::trajectory_values(m, d.trajectory[static_cast<size_t>(r)], values);
    for (size_t c = 0; c < columns.size(); ++c) out[c][r] = values[c];
  }
  py::dict result;
  for (size_t c = 0; c < columns.size(); ++c) result[py::str(columns[c].name)] = arrays[c];
  return result;
}

// The world of run `run` at grid point `point` of a batch field spec, as `snookie batch run`
// runs it.
World spec_world(const world::FieldSpec& spec, long point, long run) {
  if (point < 0 || point >= batch::grid_points(spec))
    throw py::index_error("point " + std::to_string(point) + " outside the spec's " +
                          std::to_string(batch::grid_points(spec)) + " grid points");
  if (run < 0) throw py::index_error("run must be >= 0");
  std::vector<Override> overrides;
  for (const world::Override& o : batch::run_overrides(spec, point, run))
    overrides.push_back({o.key, o.value});
  return World::parse(spec.base_world, spec.base_name, spec.base_dir.string(), overrides);
}

// The environments' info: the time, the episode's place in its field spec and its outcome
// ("ok" while it goes on). The keys are made once (and never freed: they outlive the module).
py::dict episode_info(const AvoidanceTask& t, bool ended) {
  static const py::str* const keys[] = {new py::str("time"), new py::str("point"),
                                        new py::str("run"), new py::str("outcome")};
  py::dict info;
  info[*keys[0]] = t.time();
  info[*keys[1]] = t.point;
  info[*keys[2]] = t.run;
  info[*keys[3]] = ended ? result_name(t.result()) : "ok";
  return info;
}

// Threads that run one job per index at once (the vector environment's engine), the GIL
// released meanwhile: the calling thread and threads - 1 workers take the indices in turn. A
// step of one environment takes microseconds, less than a thread takes to wake from sleep, so
// idle workers spin for up to kSpin before they sleep. A Python controller takes the GIL at
// its ticks, so it works here too, one at a time.
//
// The indices are handed out through one atomic ticket, (call << 32) | next index: a thread
// claims index i of call c only by moving the ticket from (c, i) to (c, i + 1), so that a
// thread still looping from an earlier call cannot claim a job of the next one. Between calls
// the ticket is closed (index kClosed), and only then do the job and its count change.
class StepPool {
 public:
  explicit StepPool(int threads) : threads_(threads) {
    if (threads < 1) throw py::value_error("threads must be >= 1");
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
  }
  ~StepPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  int threads() const { return threads_; }

  // job(i) for i in [0, n), spread over the threads; rethrows the first exception. Calls from
  // several Python threads take turns.
  void run(size_t n, const std::function<void(size_t)>& job) {
    if (n >= kClosed) throw py::value_error("too many jobs");
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> turn(run_mutex_);
      job_.store(&job, std::memory_order_relaxed);
      count_.store(static_cast<std::uint32_t>(n), std::memory_order_relaxed);
      pending_.store(n, std::memory_order_relaxed);
      error_ = nullptr;
      const std::uint64_t call = (ticket_.load() >> 32) + 1;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ticket_.store(call << 32, std::memory_order_release);
      }
      if (!workers_.empty() && n > 1) wake_.notify_all();
      take_jobs(call);
      spin([this] { return pending_.load(std::memory_order_acquire) == 0; });
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [this] { return pending_.load() == 0; });
      ticket_.store((call << 32) | kClosed);
    }
    if (error_) std::rethrow_exception(error_);
  }

 private:
  static constexpr std::uint64_t kClosed = 0xffffffffu;
  static constexpr auto kSpin = std::chrono::microseconds(50);

  // Spins until done() or kSpin has passed.
  template <typename Done>
  static void spin(Done done) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int k = 0; !done(); ++k) {
      if ((k & 63) == 63 && std::chrono::steady_clock::now() > until) return;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
  }

  void take_jobs(std::uint64_t call) {
    for (;;) {
      std::uint64_t t = ticket_.load(std::memory_order_acquire);
      if ((t >> 32) != call) return;
      const std::uint64_t i = t & kClosed;
      if (i >= count_.load(std::memory_order_relaxed)) return;
      if (!ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel)) continue;
      try {
        (*job_.load(std::memory_order_relaxed))(static_cast<size_t>(i));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lock(mutex_);
        done_.notify_all();
      }
    }
  }

  void work() {
    std::uint64_t seen = 0;
    for (;;) {
      spin([&] { return (ticket_.load(std::memory_order_acquire) >> 32) != seen; });
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || (ticket_.load() >> 32) != seen; });
        if (stop_) return;
        seen = ticket_.load() >> 32;
      }
      take_jobs(seen);
    }
  }

  int threads_ = 1;
  std::vector<std::thread> workers_;
  std::mutex run_mutex_, mutex_;
  std::condition_variable wake_, done_;
  bool stop_ = false;
  std::atomic<std::uint64_t> ticket_{kClosed};  // call 0, closed
  std::atomic<const std::function<void(size_t)>*> job_{nullptr};
  std::atomic<std::uint32_t> count_{0};
  std::atomic<size_t> pending_{0};
  std::exception_ptr error_;
};

// A 1-D or 2-D float64 or bool array, C-contiguous and writeable, with `rows` rows.
template <typename T>
T* output(py::array_t<T>& a, py::ssize_t rows, py::ssize_t cols, const char* name) {
  const bool shape = cols == 0 ? a.ndim() == 1 && a.shape(0) == rows
                               : a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == cols;
  if (!shape || !(a.flags() & py::array::c_style) || !a.writeable())
    throw py::value_error(std::string(name) + ": expected a writeable C-contiguous array of " +
                          std::to_string(rows) + (cols ? " x " + std::to_string(cols) : "") +
                          " elements");
  return a.mutable_data();
}

// The run so far as the `snookie render` image: a perspective view beside top and side views,
// through a run folder in a temporary directory. height × width × 3 bytes.
py::array_t<std::uint8_t> render_image(const Simulation& s, int width, int height) {
  if (width < 16 || height < 16) throw py::value_error("width and height must be >= 16");
#ifndef SNOOKIE_HAVE_RENDER
  (void)s;
  throw std::runtime_error("this build has no renderer (SNOOKIE_BUILD_RENDER=OFF)");
#else
  std::string pattern = (std::filesystem::temp_directory_path() / "snookie-render-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot make a temporary folder");
  const std::filesystem::path dir = pattern;
  struct Remove {
    std::filesystem::path dir;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } remove{dir};
  s.write_run_folder(dir.string());
  const render::RunRecord run = render::load_run(dir);
  static const bool tuned = (render::tune_allocator_for_rendering(), true);
  (void)tuned;
  std::unique_ptr<render::Backend> backend = render::make_backend();
  if (!backend->available())
    throw std::runtime_error("this build renders no 3-D views (backend '" + backend->name() + "')");
  render::ImageOptions options;
  options.width = width;
  options.height = height;
  const render::Image image = render::render_views(*backend, run, options);
  py::array_t<std::uint8_t> out({image.height(), image.width(), 3});
  auto w = out.mutable_unchecked<3>();
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const render::Rgba& c = image.at(x, y);
      w(y, x, 0) = c.r;
      w(y, x, 1) = c.g;
      w(y, x, 2) = c.b;
    }
  }
  return out;
#endif
}

}  // namespace
}  // namespace snookie

PYBIND11_MODULE(_snookie, m) {
  using namespace snookie;
  m.doc() =
      "The simulator of the lateral-line vehicle Snookie: worlds, simulations, the thermistor "
      "and the drag rig. Import it as `snookie`.";

  static py::exception<Error> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input: a malformed world or vehicle file, an override, or an option out of range. "
      "Attributes: file, line, column (1-based, 0 when unknown), key (the dotted path), "
      "message (what was expected).";
  input_error_type = input_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error_type)(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("column") = e.column();
      err.attr("key") = e.key();
      err.attr("message") = e.message();
      PyErr_SetObject(input_error_type.ptr(), err.ptr());
    }
  });

  m.attr("__version__") = version();

  py::enum_<Result>(m, "Result", "How a run ended (or stands so far).")
      .value("OK", Result::kOk, "no contact (so far)")
      .value("COLLISION", Result::kCollision, "the hull touched an obstacle")
      .value("DIVERGED", Result::kDiverged, "the state became non-finite; the run stopped")
      .value("REACHED", Result::kReached, "the world's goal reached without contact")
      .value("TIMEOUT", Result::kTimeout, "the goal not reached by the end, without contact")
      .def_property_readonly("label", [](Result r) { return std::string(result_name(r)); });
  py::enum_<Phase>(m, "Phase", "Phase of the wall-avoidance manoeuvre (paper §VI).")
      .value("CRUISE", Phase::kCruise)
      .value("REVERSE", Phase::kReverse)
      .value("TURN", Phase::kTurn);

  py::class_<SetPoints>(m, "SetPoints", "The autopilot's set points (paper §V-D).")
      .def(py::init([](double speed, double depth, double bearing, double pitch) {
             return SetPoints{speed, depth, bearing, pitch};
           }),
           py::arg("speed") = 0.1, py::arg("depth") = 0.0, py::arg("bearing") = 0.0,
           py::arg("pitch") = 0.0)
      .def_readwrite("speed", &SetPoints::speed, "forward speed [m/s]")
      .def_readwrite("depth", &SetPoints::depth, "[m]")
      .def_readwrite("bearing", &SetPoints::bearing, "heading [rad]")
      .def_readwrite("pitch", &SetPoints::pitch, "[rad]")
      .def("__repr__", [](const SetPoints& s) {
        std::ostringstream o;
        o << "SetPoints(speed=" << s.speed << ", depth=" << s.depth << ", bearing=" << s.bearing
          << ", pitch=" << s.pitch << ")";
        return o.str();
      });

  py::class_<Imu>(m, "Imu", "An IMU reading (SI units; angles R_WB = Rz(yaw) Ry(pitch) Rx(roll)).")
      .def_readonly("depth", &Imu::depth, "depth of the centre of gravity, -z [m]")
      .def_readonly("roll", &Imu::roll, "[rad]")
      .def_readonly("pitch", &Imu::pitch, "positive nose down [rad]")
      .def_readonly("yaw", &Imu::yaw, "heading from +x towards +y [rad]")
      .def_readonly("p", &Imu::p, "body rate about x [rad/s]")
      .def_readonly("q", &Imu::q, "body rate about y [rad/s]")
      .def_readonly("r", &Imu::r, "body rate about z [rad/s]");
  py::class_<ControllerInput>(m, "ControllerInput", "What a controller sees at its tick.")
      .def_readonly("time", &ControllerInput::time, "[s]")
      .def_readonly("imu", &ControllerInput::imu)
      .def_property_readonly(
          "sensor_voltages", [](const ControllerInput& in) { return copy(in.sensor_voltages); },
          "U of each flow sensor, vehicle-file order [V] (a copy)");

  py::class_<State>(m, "State", "The body frame's state at one time (a copy).")
      .def_readonly("time", &State::time, "[s]")
      .def_readonly("position", &State::position, "centre of gravity, world frame [m]")
      .def_readonly("orientation", &State::orientation, "body to world, (w, x, y, z)")
      .def_readonly("roll", &State::roll, "[rad]")
      .def_readonly("pitch", &State::pitch, "[rad]")
      .def_readonly("yaw", &State::yaw, "[rad]")
      .def_readonly("velocity", &State::velocity, "body frame [m/s]")
      .def_readonly("angular_velocity", &State::angular_velocity, "body frame [rad/s]");

  py::class_<Contact>(m, "Contact", "A hull contact with an obstacle.")
      .def_readonly("obstacle", &Contact::obstacle, "the obstacle's name")
      .def_readonly("obstacle_index", &Contact::obstacle_index)
      .def_readonly("time", &Contact::time, "[s]")
      .def_readonly("point", &Contact::point, "on the obstacle, world frame [m]")
      .def_readonly("depth", &Contact::depth, "penetration [m]");
  py::class_<AvoidanceEvent>(m, "AvoidanceEvent",
                             "A transition of the avoidance state machine; the first REVERSE "
                             "is the wall detection.")
      .def_readonly("time", &AvoidanceEvent::time, "[s]")
      .def_readonly("phase", &AvoidanceEvent::phase, "the phase entered")
      .def_readonly("position", &AvoidanceEvent::position, "world frame [m]")
      .def_readonly("estimated_direction", &AvoidanceEvent::estimated_direction)
      .def_readonly("true_direction", &AvoidanceEvent::true_direction)
      .def_readonly("angle_error", &AvoidanceEvent::angle_error, "[rad]")
      .def_readonly("desired_bearing", &AvoidanceEvent::desired_bearing, "[rad]")
      .def_readonly("obstacle_distance", &AvoidanceEvent::obstacle_distance,
                    "nose centre to the nearest obstacle in range [m]; inf when none");
  py::class_<Outcome>(m, "Outcome", "How a run ended: the collision outcome and its metrics.")
      .def_readonly("result", &Outcome::result)
      .def_readonly("first_contact", &Outcome::first_contact, "a Contact, or None")
      .def_readonly("contact_steps", &Outcome::contact_steps)
      .def_readonly("min_clearance", &Outcome::min_clearance, "[m]; inf without obstacles")
      .def_readonly("events", &Outcome::events, "the AvoidanceEvents")
      .def_readonly("stop_point", &Outcome::stop_point, "[m], or None")
      .def_readonly("path_to_detection", &Outcome::path_to_detection, "[m]")
      .def_readonly("path_detection_to_stop", &Outcome::path_detection_to_stop, "[m]")
      .def_readonly("diverged_reason", &Outcome::diverged_reason)
      .def_readonly("time", &Outcome::time, "simulated [s]")
      .def_readonly("distance_travelled", &Outcome::distance_travelled, "[m]")
      .def_readonly("max_speed", &Outcome::max_speed, "[m/s]")
      .def_readonly("goal_time", &Outcome::goal_time, "[s], or None")
      .def("__repr__", [](const Outcome& o) {
        std::ostringstream s;
        s << "Outcome(result=" << result_name(o.result) << ", time=" << o.time
          << ", min_clearance=" << o.min_clearance << ", events=" << o.events.size() << ")";
        return s.str();
      });

  py::class_<VehicleInfo>(m, "VehicleInfo", "The vehicle's derived constants (paper §II, §V).")
      .def_readonly("name", &VehicleInfo::name)
      .def_readonly("radius", &VehicleInfo::radius, "hull and nose radius [m]")
      .def_readonly("length", &VehicleInfo::length, "[m]")
      .def_readonly("mass", &VehicleInfo::mass, "[kg]")
      .def_readonly("volume", &VehicleInfo::volume, "[m³]")
      .def_readonly("thrusters", &VehicleInfo::thrusters, "names, in command order")
      .def_readonly("max_thrust", &VehicleInfo::max_thrust, "per thruster [N]")
      .def_readonly("sensors", &VehicleInfo::sensors, "names, in voltage order");

  py::class_<World>(m, "World",
                    "A world: water, vehicle, start and obstacles (docs/world-format.md). "
                    "A value: copy.copy() it to make variants.")
      .def(py::init<>(), "Open water with the built-in Snookie at rest at the origin.")
      .def_static(
          "load",
          [](const std::string& file, const py::dict& overrides) {
            return World::load(file, overrides_of(overrides));
          },
          py::arg("path"), py::arg("overrides") = py::dict(),
          "A world file. `overrides` maps key paths ('mission.speed', 'obstacles[0].radius') to "
          "values (str as YAML text, numbers, bools, lists), set over the file's in order. "
          "Raises InputError.")
      .def_static(
          "from_yaml",
          [](const std::string& yaml, const std::string& name, const std::string& base_dir,
             const py::dict& overrides) {
            return World::parse(yaml, name, base_dir, overrides_of(overrides));
          },
          py::arg("yaml"), py::arg("name") = "<string>", py::arg("base_dir") = ".",
          py::arg("overrides") = py::dict(),
          "A world from YAML text; `name` stands for the file in messages, `base_dir` resolves "
          "its relative paths. Raises InputError.")
      .def("resolved_yaml", &World::resolved_yaml,
           "The world with every default written out, as YAML (it loads back to the same world).")
      .def_property_readonly("file", &World::file, "the world file; empty when built in code")
      .def_property_readonly("vehicle", &World::vehicle)
      .def_property_readonly("duration", &World::duration, "[s]")
      .def_property_readonly(
          "control_rate", [](const World& w) { return w.mission().control_rate; },
          "the controller's rate [Hz]")
      .def_property_readonly(
          "autopilot", [](const World& w) { return w.mission().autopilot; },
          "whether the world flies a mission (else its open-loop schedule, if any)")
      .def_property_readonly("dt", &World::dt, "physics step [s]")
      .def_property_readonly("obstacle_names",
                             [](const World& w) {
                               std::vector<std::string> names;
                               for (const Obstacle& o : w.obstacles()) names.push_back(o.name);
                               return names;
                             })
      .def("add_wall", &World::add_wall, py::arg("name"), py::arg("point"), py::arg("normal"),
           py::return_value_policy::reference_internal,
           "An infinite plane through `point`, `normal` into the water.")
      .def("add_sphere", &World::add_sphere, py::arg("name"), py::arg("center"), py::arg("radius"),
           py::return_value_policy::reference_internal)
      .def("add_cylinder", &World::add_cylinder, py::arg("name"), py::arg("center"),
           py::arg("axis"), py::arg("radius"), py::arg("length"),
           py::return_value_policy::reference_internal)
      .def("add_yaml", &World::add_yaml, py::arg("obstacle"), py::arg("base_dir") = ".",
           py::return_value_policy::reference_internal,
           "An obstacle from its YAML map, as in a world file's `obstacles` list.")
      .def("__copy__", [](const World& w) { return World(w); })
      .def("__deepcopy__", [](const World& w, py::dict) { return World(w); });

  py::class_<Simulation>(m, "Simulation",
                         "One run of a World. The state and sensor properties are read-only "
                         "NumPy views of the simulation's memory: they change in place as it "
                         "steps, and keep it alive.")
      .def(py::init(&make_simulation), py::arg("world"), py::kw_only(),
           py::arg("duration") = py::none(), py::arg("dt") = py::none(),
           py::arg("stop_on_contact") = py::none(), py::arg("sensor_integrator") = py::none(),
           py::arg("record_interval") = py::none(), py::arg("set_points") = py::none(),
           py::arg("avoidance") = py::none(), py::arg("control_rate") = py::none(),
           py::arg("controller") = py::none(),
           "Copies the world. Options override the world's: duration, dt [s]; stop_on_contact; "
           "sensor_integrator ('fast' or 'paper'); record_interval [s] (0: every step); "
           "set_points (turns the autopilot on); avoidance (wall avoidance on or off); "
           "control_rate [Hz]; controller, in place of the autopilot: ThrusterCommands (fast: "
           "the simulation reads what Python wrote into them), or a callable "
           "f(ControllerInput) -> one command per thruster in [-1, 1] (slow: Python at every "
           "tick). Raises InputError.")
      .def(
          "step",
          [](Simulation& s, long n) {
            long done = 0;
            py::gil_scoped_release release;
            while (done < n && s.step()) ++done;
            return done;
          },
          py::arg("n") = 1,
          "Up to n physics steps, without the GIL; returns how many were made (fewer at the "
          "end).")
      .def("run", &Simulation::run, py::return_value_policy::copy,
           py::call_guard<py::gil_scoped_release>(),
           "Steps to the end of the run, without the GIL; returns the Outcome.")
      .def("run_for", &Simulation::run_for, py::arg("seconds"),
           py::call_guard<py::gil_scoped_release>(),
           "Steps for `seconds` (whole steps) or to the end.")
      .def("render", &render_image, py::arg("width") = 960, py::arg("height") = 540,
           "The run so far as an RGB image (height × width × 3, uint8): a perspective view "
           "beside top and side views, as `snookie render` draws them.")
      .def_property_readonly("done", &Simulation::done)
      .def_property_readonly("time", &Simulation::time, "[s]")
      .def_property_readonly("step_count", &Simulation::step_count)
      .def_property_readonly("dt", &Simulation::dt, "[s]")
      .def_property_readonly("duration", &Simulation::duration, "[s]")
      .def_property_readonly("outcome", &Simulation::outcome, py::return_value_policy::copy,
                             "The Outcome so far (a copy; final once done).")
      .def_property_readonly("phase", &Simulation::phase)
      .def_property_readonly(
          "result", [](const Simulation& s) { return s.outcome().result; },
          "The outcome's result so far (without copying the outcome).")
      .def_property("set_points", &Simulation::set_points, &Simulation::set_set_points,
                    "The autopilot's set points; a new value takes effect at the next tick.")
      .def("state", &Simulation::state, "The body frame's state (a copy).")
      .def_property_readonly(
          "imu",
          [](const Simulation& s) {
            const control::ImuReading& r = Access::data(s).imu;
            return Imu{r.depth, r.roll, r.pitch, r.yaw, r.p, r.q, r.r};
          },
          "The IMU reading the controller took at its last tick (noise included; zeros before "
          "the first step).")
      .def_property_readonly("world", &Simulation::world, py::return_value_policy::copy)
      .def("trajectory", &trajectory,
           "The recorded samples: a dict from the columns of trajectory.csv to NumPy arrays.")
      .def(
          "write_run_folder",
          [](const Simulation& s, const std::string& folder) { s.write_run_folder(folder); },
          py::arg("folder"), "Writes trajectory.csv, world.resolved.yaml and summary.json.")
      .def_property_readonly(
          "position",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).p_WB.data(), 3, self);
          },
          "Centre of gravity, world frame [m] (view).")
      .def_property_readonly(
          "orientation_xyzw",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).q_WB.coeffs().data(), 4, self);
          },
          "Body-to-world quaternion (x, y, z, w), the memory's order (view).")
      .def_property_readonly(
          "velocity",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).v_B.data(), 3, self);
          },
          "Body-frame velocity (u, v, w) [m/s] (view).")
      .def_property_readonly(
          "angular_velocity",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).w_B.data(), 3, self);
          },
          "Body-frame angular velocity (p, q, r) [rad/s] (view).")
      .def_property_readonly(
          "thrust",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).thrust, self);
          },
          "Per-thruster force, vehicle-file order [N] (view).")
      .def_property_readonly(
          "sensor_speed",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).sensor_speed, self);
          },
          "Flow speed along each sensor's preferred direction v_s [m/s] (view).")
      .def_property_readonly(
          "sensor_temperature",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).sensor_temperature, self);
          },
          "Thermistor temperatures [K] (view).")
      .def_property_readonly(
          "sensor_voltage",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).sensor_voltage, self);
          },
          "Sensor voltages U [V] (view).")
      .def_property_readonly(
          "filtered_voltage",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).filtered_voltage, self);
          },
          "The wall detector's high-pass filtered input [V] (view; empty without avoidance).")
      .def_property_readonly(
          "sensor_plane_distance",
          [](py::object self) {
            return view(Access::data(self.cast<const Simulation&>()).sensor_plane_distance, self);
          },
          "Distance of each sensor to the nearest obstacle's tangent plane [m]; inf when none "
          "(view).");

  py::class_<HeldCommands, std::shared_ptr<HeldCommands>>(
      m, "ThrusterCommands",
      "Thruster commands for Simulation(controller=...): write them into `values`, a NumPy view "
      "the simulation reads at each controller tick (no Python in its loop).")
      .def(py::init<size_t>(), py::arg("n") = 6)
      .def_property_readonly(
          "values",
          [](py::object self) {
            std::vector<double>& c = self.cast<HeldCommands&>().commands();
            return py::array_t<double>({static_cast<py::ssize_t>(c.size())},
                                       {static_cast<py::ssize_t>(sizeof(double))}, c.data(), self);
          },
          "One command per thruster, vehicle-file order, in [-1, 1] (outside: clipped); "
          "writable.");

  py::class_<world::FieldSpec>(m, "FieldSpec",
                               "A batch field spec (docs/batch.md): the worlds `snookie batch "
                               "run` draws.")
      .def_static(
          "load", [](const std::string& path) { return world::load_field_spec(path); },
          py::arg("path"), "Reads and checks a spec file. Raises InputError.")
      .def_property_readonly("file", [](const world::FieldSpec& s) { return s.file; })
      .def_property_readonly("seed", [](const world::FieldSpec& s) { return s.seed; })
      .def_property_readonly("runs_per_point",
                             [](const world::FieldSpec& s) { return s.runs_per_point; })
      .def_property_readonly("grid_points",
                             [](const world::FieldSpec& s) { return batch::grid_points(s); })
      .def("world", &spec_world, py::arg("point"), py::arg("run"),
           "The world of run `run` at grid point `point`, exactly as the batch runs it "
           "(any run >= 0, not only the spec's runs_per_point).");

  py::class_<StepPool>(m, "StepPool",
                       "Threads that step many simulations at once with the GIL released.")
      .def(py::init<int>(), py::arg("threads"))
      .def_property_readonly("threads", &StepPool::threads)
      .def(
          "step",
          [](StepPool& pool, const std::vector<Simulation*>& sims, long n) {
            for (const Simulation* sim : sims)
              if (sim == nullptr) throw py::value_error("simulations: None in the list");
            std::vector<long> made(sims.size(), 0);
            pool.run(sims.size(), [&](size_t i) {
              while (made[i] < n && sims[i]->step()) ++made[i];
            });
            return made;
          },
          py::arg("simulations"), py::arg("n"),
          "Up to n physics steps of each simulation (a list); returns how many each made.")
      .def(
          "step_tasks",
          [](StepPool& pool, const std::vector<AvoidanceTask*>& tasks,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& actions,
             py::array_t<double>& obs, py::array_t<double>& rewards, py::array_t<bool>& terminated,
             py::array_t<bool>& truncated, py::array_t<bool>& ended) {
            const py::ssize_t n = static_cast<py::ssize_t>(tasks.size());
            for (const AvoidanceTask* t : tasks)
              if (t == nullptr) throw py::value_error("tasks: None in the list (reset first)");
            py::ssize_t width = 0;
            for (AvoidanceTask* t : tasks) width = std::max<py::ssize_t>(width, t->action_size());
            if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) < width)
              throw py::value_error("actions: expected " + std::to_string(n) + " rows of " +
                                    std::to_string(width));
            const double* a = actions.data();
            const py::ssize_t stride = actions.shape(1);
            double* o = output(obs, n, python::kObservationSize, "obs");
            double* r = output(rewards, n, 0, "rewards");
            bool* te = output(terminated, n, 0, "terminated");
            bool* tr = output(truncated, n, 0, "truncated");
            bool* end = output(ended, n, 0, "ended");
            const std::vector<bool> skip(end, end + n);
            pool.run(tasks.size(), [&](size_t i) {
              if (skip[i]) return;
              tasks[i]->step(a + i * stride, o + i * python::kObservationSize, r[i], te[i], tr[i]);
              end[i] = te[i] || tr[i];
            });
            py::list infos(n), skipped;  // a new list's items are null: each one is set
            for (py::ssize_t i = 0; i < n; ++i) {
              if (skip[static_cast<size_t>(i)]) {
                infos[i] = py::none();
                skipped.append(i);
              } else {
                infos[i] = episode_info(*tasks[static_cast<size_t>(i)], te[i] || tr[i]);
              }
            }
            return py::make_tuple(std::move(infos), std::move(skipped));
          },
          py::arg("tasks"), py::arg("actions"), py::arg("obs").noconvert(),
          py::arg("rewards").noconvert(), py::arg("terminated").noconvert(),
          py::arg("truncated").noconvert(), py::arg("ended").noconvert(),
          "One step of each task whose `ended` flag is not set, into the given rows; `ended` "
          "becomes terminated or truncated. (infos, the indices skipped), an info None where "
          "skipped.");

  py::class_<AvoidanceTask>(m, "_AvoidanceTask",
                            "The per-step work of snookie.env.AvoidanceEnv (see its docstring).")
      .def(py::init([](Simulation& sim, std::shared_ptr<HeldCommands> commands, double filter_tau,
                       double progress_weight, double clearance_weight, double clearance_range,
                       double collision_reward, double goal_reward) {
             return std::make_unique<AvoidanceTask>(
                 sim, std::move(commands),
                 python::TaskParams{filter_tau, progress_weight, clearance_weight, clearance_range,
                                    collision_reward, goal_reward});
           }),
           py::arg("simulation"), py::arg("commands"), py::arg("filter_tau"),
           py::arg("progress_weight"), py::arg("clearance_weight"), py::arg("clearance_range"),
           py::arg("collision_reward"), py::arg("goal_reward"), py::keep_alive<1, 2>())
      .def(
          "observe",
          [](AvoidanceTask& t, py::array_t<double>& obs) {
            t.observe(output(obs, python::kObservationSize, 0, "obs"));
          },
          py::arg("obs").noconvert())
      .def(
          "step",
          [](AvoidanceTask& t,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
            if (action.ndim() != 1 || action.shape(0) != t.action_size())
              throw py::value_error("action: expected " + std::to_string(t.action_size()) +
                                    " numbers");
            py::array_t<double> obs(python::kObservationSize);
            double* o = obs.mutable_data();
            double reward = 0;
            bool terminated = false, truncated = false;
            {
              py::gil_scoped_release release;
              t.step(action.data(), o, reward, terminated, truncated);
            }
            return py::make_tuple(std::move(obs), reward, terminated, truncated,
                                  episode_info(t, terminated || truncated));
          },
          py::arg("action"), "(obs, reward, terminated, truncated, info): the environment's step.")
      .def("info", &episode_info, py::arg("ended"), "The environment's info dict now.")
      .def_readwrite("point", &AvoidanceTask::point)
      .def_readwrite("run", &AvoidanceTask::run);

  py::class_<Thermistor>(m, "Thermistor", "Constants of eqs (1)-(4); the defaults are the paper's.")
      .def(py::init<>())
      .def_readwrite("A", &Thermistor::A, "still-water heat conductance [W/K]")
      .def_readwrite("B", &Thermistor::B, "flow-dependent conductance [W/(K (m/s)^n)]")
      .def_readwrite("n", &Thermistor::n, "flow exponent")
      .def_readwrite("C", &Thermistor::C, "thermal capacity [J/K]")
      .def_readwrite("beta", &Thermistor::beta, "[K]")
      .def_readwrite("R0", &Thermistor::R0, "resistance at T0 [Ω]")
      .def_readwrite("T0", &Thermistor::T0, "[K]")
      .def_readwrite("current", &Thermistor::current, "heating current I [A]");
  py::class_<SteadyState>(m, "SteadyState", "The sensor in a steady flow.")
      .def_readonly("speed", &SteadyState::speed, "[m/s]")
      .def_readonly("temperature", &SteadyState::temperature, "[K]")
      .def_readonly("resistance", &SteadyState::resistance, "[Ω]")
      .def_readonly("voltage", &SteadyState::voltage, "[V]")
      .def_readonly("sensitivity", &SteadyState::sensitivity, "dU/dv [V s/m]; NaN at v = 0")
      .def_readonly("time_constant", &SteadyState::time_constant, "[s]");
  m.def("thermistor_steady_state", &thermistor_steady_state, py::arg("thermistor"),
        py::arg("speed"), py::arg("water_temperature") = 293.15,
        "The sensor's steady state in a flow of `speed` [m/s] (paper §III). Raises InputError.");

  py::class_<RigSensor>(m, "RigSensor", "A sensor on the drag rig's sphere.")
      .def(py::init([](std::string name, double polar, double azimuth, Thermistor t) {
             return RigSensor{std::move(name), polar, azimuth, t};
           }),
           py::arg("name"), py::arg("polar") = M_PI / 2, py::arg("azimuth") = 0.0,
           py::arg("thermistor") = Thermistor())
      .def_readwrite("name", &RigSensor::name)
      .def_readwrite("polar", &RigSensor::polar, "from the direction of motion [rad]")
      .def_readwrite("azimuth", &RigSensor::azimuth, "about it, 0 facing the cylinder [rad]")
      .def_readwrite("thermistor", &RigSensor::thermistor);
  py::class_<DragRig>(m, "DragRig",
                      "Fig. 6: a sphere dragged along +x past a vertical cylinder on its +y side.")
      .def(py::init<>())
      .def_readwrite("sphere_radius", &DragRig::sphere_radius, "[m]")
      .def_readwrite("speed", &DragRig::speed, "[m/s]")
      .def_readwrite("cylinder_radius", &DragRig::cylinder_radius, "[m]")
      .def_readwrite("cylinder_offset", &DragRig::cylinder_offset, "axis to the path [m]")
      .def_readwrite("half_window", &DragRig::half_window, "[s]")
      .def_readwrite("dt", &DragRig::dt, "[s]")
      .def_readwrite("water_temperature", &DragRig::water_temperature, "[K]")
      .def_readwrite("flow_model", &DragRig::flow_model, "'mirror' (the paper's) or 'exact'")
      .def_readwrite("sensors", &DragRig::sensors, "a list of RigSensor (assign a new list)");
  m.def(
      "run_drag_rig",
      [](const DragRig& rig) {
        const DragRigTrace t = run_drag_rig(rig);
        py::dict d;
        d["time"] = copy(t.time);
        d["voltage"] = matrix(t.voltage);
        d["speed"] = matrix(t.speed);
        return d;
      },
      py::arg("rig"),
      "Runs the rig: a dict of time [s] (0 at the closest approach), voltage and speed "
      "(sensors × samples) [V], [m/s]. Raises InputError.");
  m.def("cylinder_offset_for_sensor_gap", &cylinder_offset_for_sensor_gap, py::arg("sphere_radius"),
        py::arg("cylinder_radius"), py::arg("gap"),
        "The cylinder offset that puts its surface `gap` [m] from the sensor facing it.");
}

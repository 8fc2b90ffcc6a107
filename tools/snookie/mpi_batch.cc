#include "mpi_batch.h"

#include <cstdlib>

#ifdef SNOOKIE_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "snookie/error.h"
#endif

namespace snookie::cli::mpi {

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

#ifdef SNOOKIE_HAVE_MPI
namespace {

constexpr int kReady = 1;  // a rank asks for a run: JSON {sha, row (the last one's, or null)}
constexpr int kWork = 2;   // rank 0 answers: [point, run, runs per point], or point -1: stop

nlohmann::json optional(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}
std::optional<double> optional(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

// A row as JSON: doubles written to round-trip exactly, so the row rank 0 writes is the row the
// other rank made.
nlohmann::json to_json(const batch::RunRow& r) {
  return {{"point", r.point},
          {"run", r.run},
          {"seed", r.seed},
          {"drawn", r.drawn},
          {"grid", r.grid},
          {"outcome", r.outcome},
          {"error", r.error},
          {"contact_time", optional(r.contact_time)},
          {"contact_obstacle", r.contact_obstacle},
          {"detection_time", optional(r.detection_time)},
          {"angle_error_deg", optional(r.angle_error_deg)},
          {"min_clearance", optional(r.min_clearance)},
          {"path_length", r.path_length},
          {"simulated_s", r.simulated_s},
          {"wall_s", r.wall_s},
          {"detection_distance", optional(r.detection_distance)},
          {"goal_time", optional(r.goal_time)},
          {"contact_point", {optional(r.contact_x), optional(r.contact_y), optional(r.contact_z)}},
          {"detections", r.detections},
          {"false_detections", r.false_detections}};
}

batch::RunRow from_json(const nlohmann::json& j) {
  batch::RunRow r;
  r.point = j.at("point").get<long>();
  r.run = j.at("run").get<long>();
  r.seed = j.at("seed").get<std::string>();
  r.drawn = j.at("drawn").get<std::string>();
  r.grid = j.at("grid").get<std::string>();
  r.outcome = j.at("outcome").get<std::string>();
  r.error = j.at("error").get<std::string>();
  r.contact_time = optional(j.at("contact_time"));
  r.contact_obstacle = j.at("contact_obstacle").get<std::string>();
  r.detection_time = optional(j.at("detection_time"));
  r.angle_error_deg = optional(j.at("angle_error_deg"));
  r.min_clearance = optional(j.at("min_clearance"));
  r.path_length = j.at("path_length").get<double>();
  r.simulated_s = j.at("simulated_s").get<double>();
  r.wall_s = j.at("wall_s").get<double>();
  r.detection_distance = optional(j.at("detection_distance"));
  r.goal_time = optional(j.at("goal_time"));
  r.contact_x = optional(j.at("contact_point").at(0));
  r.contact_y = optional(j.at("contact_point").at(1));
  r.contact_z = optional(j.at("contact_point").at(2));
  r.detections = j.at("detections").get<long>();
  r.false_detections = j.at("false_detections").get<long>();
  return r;
}

void send_work(int to, long point, long run, long per_point) {
  const long work[3] = {point, run, per_point};
  MPI_Send(work, 3, MPI_LONG, to, kWork, MPI_COMM_WORLD);
}

}  // namespace

Session::Session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

void Session::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

batch::RemoteRuns coordinator(const Session& session, const std::string& spec_sha256,
                              long runs_per_point) {
  auto stopped = std::make_shared<int>(0);  // ranks told to stop
  const int others = session.size() - 1;
  return [stopped, others, spec_sha256, runs_per_point](const batch::TakeRun& take,
                                                        const batch::DeliverRow& deliver) {
    while (*stopped < others) {
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kReady, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) break;
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(static_cast<size_t>(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kReady, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      const nlohmann::json message = nlohmann::json::parse(text);
      if (message.at("sha").get<std::string>() != spec_sha256) {
        throw Error("<mpi>", 0, 0, "spec",
                    "rank " + std::to_string(status.MPI_SOURCE) +
                        " read another spec than rank 0; expected every rank to read the same "
                        "file");
      }
      if (!message.at("row").is_null()) deliver(from_json(message.at("row")));
      long point = 0, run = 0;
      if (take(point, run)) {
        send_work(status.MPI_SOURCE, point, run, runs_per_point);
      } else {
        send_work(status.MPI_SOURCE, -1, -1, 0);
        ++*stopped;
      }
    }
    return *stopped < others;
  };
}

void serve_runs(world::FieldSpec spec, const std::string& spec_sha256) {
  nlohmann::json last = nullptr;
  while (true) {
    const std::string text = nlohmann::json{{"sha", spec_sha256}, {"row", last}}.dump();
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
    long work[3] = {0, 0, 0};
    MPI_Recv(work, 3, MPI_LONG, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (work[0] < 0) return;
    spec.runs_per_point = work[2];
    last = to_json(batch::run_one(spec, work[0], work[1]));
  }
}
#endif

}  // namespace snookie::cli::mpi

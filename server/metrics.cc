#include "server/metrics.h"

#include <fmt/format.h>
#include <prometheus/counter.h>
#include <prometheus/exposer.h>
#include <prometheus/family.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <chrono>
#include <exception>

#include "core/kstep/map.h"
#include "foothold/v1/planner.pb.h"

namespace foothold::server {
namespace {

using grpc::experimental::InterceptionHookPoints;

// Plans take microseconds (K-step) to a second (a recovery replan with a deadline).
const prometheus::Histogram::BucketBoundaries& PlanBuckets() {
  static const prometheus::Histogram::BucketBoundaries b{1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3,
                                                         1e-2, 3e-2, 0.1,  0.3,  1.0,  3.0};
  return b;
}

const prometheus::Histogram::BucketBoundaries& BuildBuckets() {
  static const prometheus::Histogram::BucketBoundaries b{0.01, 0.1, 1,   3,    10,
                                                         30,   100, 300, 1000, 3000};
  return b;
}

prometheus::ClientMetric Value(double v, bool counter) {
  prometheus::ClientMetric m;
  (counter ? m.counter.value : m.gauge.value) = v;
  return m;
}

prometheus::MetricFamily Family(std::string name, std::string help, prometheus::MetricType type,
                                double value) {
  return prometheus::MetricFamily{std::move(name),
                                  std::move(help),
                                  type,
                                  {Value(value, type == prometheus::MetricType::Counter)}};
}

// What a scrape reads from the daemon's state at that moment.
class StateCollector final : public prometheus::Collectable {
 public:
  explicit StateCollector(MapManager& maps) : maps_(maps) {}
  std::vector<prometheus::MetricFamily> Collect() const override {
    using prometheus::MetricType;
    const MapCache& cache = maps_.cache();
    return {
        Family("foothold_map_cache_hits_total", "Map lookups that found the map loaded",
               MetricType::Counter, static_cast<double>(cache.hits())),
        Family("foothold_map_cache_misses_total", "Map lookups that had to load it from the store",
               MetricType::Counter, static_cast<double>(cache.misses())),
        Family("foothold_map_cache_bytes", "Bytes of loaded maps held in memory", MetricType::Gauge,
               static_cast<double>(cache.bytes())),
        Family("foothold_map_cache_maps", "Loaded maps held in memory", MetricType::Gauge,
               static_cast<double>(cache.size())),
        Family("foothold_map_cache_budget_bytes", "The cache's byte budget (--cache-mb)",
               MetricType::Gauge, static_cast<double>(cache.budget())),
        Family("foothold_page_reserve_bytes",
               "Huge pages held faulted in for K-step builds (--page-reserve-mb)",
               MetricType::Gauge, static_cast<double>(kstep::HugePageReserveBytes())),
        Family("foothold_build_queue_length",
               "Map builds accepted and not finished (running or queued)", MetricType::Gauge,
               static_cast<double>(maps_.builds_in_flight())),
        Family("foothold_map_growths_stored_total",
               "Recovery maps grown by a query and stored as a new version", MetricType::Counter,
               Growths(MapManager::GrowthOutcome::kStored)),
        Family("foothold_map_growths_not_kept_total",
               "Growths tried for a query and dropped (the start still did not plan)",
               MetricType::Counter, Growths(MapManager::GrowthOutcome::kNotKept)),
        Family("foothold_map_growths_not_stored_total",
               "Growths that answered their query but could not be stored", MetricType::Counter,
               Growths(MapManager::GrowthOutcome::kNotStored)),
    };
  }

 private:
  double Growths(MapManager::GrowthOutcome outcome) const {
    return static_cast<double>(maps_.growths(outcome));
  }
  MapManager& maps_;
};

// Counts one Planner/Plan call: the kind from its request, the outcome from its answer.
class PlanCounter final : public grpc::experimental::Interceptor {
 public:
  explicit PlanCounter(Metrics* metrics) : metrics_(metrics) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_MESSAGE)) {
      if (const auto* request = static_cast<const v1::PlanRequest*>(methods->GetRecvMessage())) {
        kind_ = request->has_recovery() ? "recovery" : request->has_kstep() ? "kstep" : "none";
      }
    }
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_MESSAGE)) {
      if (const auto* response = static_cast<const v1::PlanResponse*>(methods->GetSendMessage())) {
        feasible_ = response->has_recovery() ? response->recovery().feasible()
                                             : response->kstep().feasible();
      }
    }
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS)) {
      const grpc::Status status = methods->GetSendStatus();
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
      metrics_->ObservePlan(
          kind_, status.ok() ? (feasible_ ? "planned" : "no_path") : CodeName(status.error_code()),
          seconds);
    }
    methods->Proceed();
  }

 private:
  static std::string CodeName(grpc::StatusCode code) {
    switch (code) {
      case grpc::StatusCode::INVALID_ARGUMENT:
        return "invalid_argument";
      case grpc::StatusCode::NOT_FOUND:
        return "not_found";
      case grpc::StatusCode::FAILED_PRECONDITION:
        return "failed_precondition";
      case grpc::StatusCode::DEADLINE_EXCEEDED:
        return "deadline_exceeded";
      case grpc::StatusCode::RESOURCE_EXHAUSTED:
        return "resource_exhausted";
      case grpc::StatusCode::UNAVAILABLE:
        return "unavailable";
      case grpc::StatusCode::CANCELLED:
        return "cancelled";
      default:
        return "error";
    }
  }

  Metrics* metrics_;
  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::string kind_ = "none";
  bool feasible_ = false;
};

class PlanCounterFactory final : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  explicit PlanCounterFactory(Metrics* metrics) : metrics_(metrics) {}
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override {
    if (std::string_view(info->method()) != "/foothold.v1.Planner/Plan") return nullptr;
    return new PlanCounter(metrics_);
  }

 private:
  Metrics* metrics_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<Metrics>> Metrics::Start(const std::string& listen,
                                                        MapManager& maps) {
  std::unique_ptr<Metrics> m(new Metrics());
  m->registry_ = std::make_shared<prometheus::Registry>();
  m->plans_ = &prometheus::BuildCounter()
                   .Name("foothold_plans_total")
                   .Help("Plan RPCs answered, by map kind and outcome")
                   .Register(*m->registry_);
  m->plan_seconds_ = &prometheus::BuildHistogram()
                          .Name("foothold_plan_seconds")
                          .Help("Plan RPC latency in the daemon, by map kind")
                          .Register(*m->registry_);
  m->builds_ = &prometheus::BuildCounter()
                    .Name("foothold_builds_total")
                    .Help("Map builds ended, by kind and outcome")
                    .Register(*m->registry_);
  m->build_seconds_ = &prometheus::BuildHistogram()
                           .Name("foothold_build_seconds")
                           .Help("Map build wall time, by kind")
                           .Register(*m->registry_);
  m->state_ = std::make_shared<StateCollector>(maps);
  try {
    m->exposer_ = std::make_unique<prometheus::Exposer>(listen, 1);
  } catch (const std::exception& e) {
    return absl::UnavailableError(
        fmt::format("--metrics-listen {}: cannot listen: {}", listen, e.what()));
  }
  m->exposer_->RegisterCollectable(m->registry_);
  m->exposer_->RegisterCollectable(m->state_);
  const std::vector<int> ports = m->exposer_->GetListeningPorts();
  const std::string host = listen.substr(0, listen.rfind(':'));
  m->address_ = fmt::format("{}:{}", host, ports.empty() ? 0 : ports.front());
  maps.set_build_observer(
      [raw = m.get()](std::string_view kind, std::string_view outcome, double seconds) {
        raw->ObserveBuild(kind, outcome, seconds);
      });
  return m;
}

Metrics::~Metrics() = default;

void Metrics::ObservePlan(std::string_view kind, std::string_view outcome, double seconds) {
  plans_->Add({{"kind", std::string(kind)}, {"outcome", std::string(outcome)}}).Increment();
  plan_seconds_->Add({{"kind", std::string(kind)}}, PlanBuckets()).Observe(seconds);
}

void Metrics::ObserveBuild(std::string_view kind, std::string_view outcome, double seconds) {
  builds_->Add({{"kind", std::string(kind)}, {"outcome", std::string(outcome)}}).Increment();
  build_seconds_->Add({{"kind", std::string(kind)}}, BuildBuckets()).Observe(seconds);
}

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface> Metrics::PlanInterceptor() {
  return std::make_unique<PlanCounterFactory>(this);
}

}  // namespace foothold::server

// Value iteration on SuiteSparse:GraphBLAS. The Bellman operator of a FactoredMdp is three
// matrix-vector products over two semirings, with matrices built once (the problem is stationary):
//
//   e  = K J         K = P kron I (n x n): e(x, s) = sum_s' P(s, s') J(x, s')      (plus, times)
//   q  = W e         W (actions x n): q(a) = gamma sum_e w_e e(node_e, s)          (plus, times)
//   J' = G q         G (n x actions) holds the stage costs g_a:                    (min, +)
//                    J'(i) = min over the actions a of i of g_a + q(a).
//
// Infeasible inputs are simply absent from G, so the minimum runs over the sparsity pattern.
// GraphBLAS.h declares its C API without extern "C" (it guards only its C++ complex types).
extern "C" {
#include <GraphBLAS.h>
}

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "detail/bellman.hpp"
#include "detail/solve_common.hpp"
#include "detail/value_iteration_loop.hpp"

namespace dpem::sdp::detail {

namespace {

class GraphBlasError : public std::runtime_error {
 public:
  GraphBlasError(const std::string& what, GrB_Info info) : std::runtime_error(what), info_(info) {}
  GrB_Info info() const { return info_; }

 private:
  GrB_Info info_;
};

void Check(GrB_Info info, const char* what) {
  if (info != GrB_SUCCESS) {
    throw GraphBlasError(std::string("GraphBLAS ") + what + " failed (GrB_Info " +
                             std::to_string(static_cast<int>(info)) + ")",
                         info);
  }
}

// GraphBLAS is initialized once per process and never finalized: it may be used again later.
void InitializeOnce() {
  static std::once_flag once;
  static GrB_Info status = GrB_SUCCESS;
  std::call_once(once, [] {
    status = GrB_init(GrB_NONBLOCKING);
    // Already initialized elsewhere in the process: also fine.
    if (status == GrB_INVALID_VALUE) status = GrB_SUCCESS;
  });
  Check(status, "initialization");
}

struct Matrix {
  GrB_Matrix m = nullptr;
  ~Matrix() {
    if (m != nullptr) GrB_Matrix_free(&m);
  }
};

struct Vector {
  GrB_Vector v = nullptr;
  ~Vector() {
    if (v != nullptr) GrB_Vector_free(&v);
  }
};

void Build(Matrix& a, GrB_Index rows, GrB_Index cols, const std::vector<GrB_Index>& i,
           const std::vector<GrB_Index>& j, const std::vector<double>& x) {
  Check(GrB_Matrix_new(&a.m, GrB_FP64, rows, cols), "matrix allocation");
  Check(GrB_Matrix_build_FP64(a.m, i.data(), j.data(), x.data(), static_cast<GrB_Index>(x.size()),
                              GrB_PLUS_FP64),
        "matrix build");
}

double Reduce(GrB_Monoid monoid, const Vector& v) {
  double out = 0.0;
  Check(GrB_Vector_reduce_FP64(&out, nullptr, monoid, v.v, nullptr), "reduction");
  return out;
}

// The GraphBLAS backend of RunValueIteration: J, T J and T J - J as GraphBLAS vectors, the
// sweep as the three products above.
class GraphBlasBackend {
 public:
  GraphBlasBackend(const Matrix& k, const Matrix& w, const Matrix& g, GrB_Index n,
                   GrB_Index n_actions, const Eigen::VectorXd& start_values)
      : k_(k), w_(w), g_(g) {
    for (Vector* v : {&j_, &tj_, &e_, &d_}) {
      Check(GrB_Vector_new(&v->v, GrB_FP64, n), "vector allocation");
    }
    Check(GrB_Vector_new(&q_.v, GrB_FP64, n_actions), "vector allocation");
    std::vector<GrB_Index> index(static_cast<std::size_t>(n));
    std::iota(index.begin(), index.end(), GrB_Index{0});
    Check(GrB_Vector_build_FP64(j_.v, index.data(), start_values.data(), n, GrB_PLUS_FP64),
          "vector build");
  }

  SweepBounds Sweep(int /*iteration*/) {
    Check(GrB_mxv(e_.v, nullptr, nullptr, GrB_PLUS_TIMES_SEMIRING_FP64, k_.m, j_.v, nullptr),
          "K J");
    Check(GrB_mxv(q_.v, nullptr, nullptr, GrB_PLUS_TIMES_SEMIRING_FP64, w_.m, e_.v, nullptr),
          "W e");
    Check(GrB_mxv(tj_.v, nullptr, nullptr, GrB_MIN_PLUS_SEMIRING_FP64, g_.m, q_.v, nullptr), "G q");
    Check(
        GrB_Vector_eWiseAdd_BinaryOp(d_.v, nullptr, nullptr, GrB_MINUS_FP64, tj_.v, j_.v, nullptr),
        "T J - J");
    SweepBounds b;  // the policy changes are not counted here
    b.lo = Reduce(GrB_MIN_MONOID_FP64, d_);
    b.hi = Reduce(GrB_MAX_MONOID_FP64, d_);
    return b;
  }
  void Accept() { std::swap(j_.v, tj_.v); }
  void Add(double c) {
    Check(
        GrB_Vector_apply_BinaryOp2nd_FP64(j_.v, nullptr, nullptr, GrB_PLUS_FP64, j_.v, c, nullptr),
        "midpoint");
  }
  // h <- h + relaxation (T h - h), with T h - h from the sweep.
  void Relax(double relaxation) {
    Check(GrB_Vector_apply_BinaryOp2nd_FP64(d_.v, nullptr, nullptr, GrB_TIMES_FP64, d_.v,
                                            relaxation, nullptr),
          "relaxation");
    Check(GrB_Vector_eWiseAdd_BinaryOp(j_.v, nullptr, nullptr, GrB_PLUS_FP64, j_.v, d_.v, nullptr),
          "update");
  }
  void Pin(int64_t state) {
    double h_ref = 0.0;
    Check(GrB_Vector_extractElement_FP64(&h_ref, j_.v, static_cast<GrB_Index>(state)),
          "reference value");
    Check(GrB_Vector_apply_BinaryOp2nd_FP64(j_.v, nullptr, nullptr, GrB_MINUS_FP64, j_.v, h_ref,
                                            nullptr),
          "normalization");
  }
  const Vector& values() const { return j_; }

 private:
  const Matrix &k_, &w_, &g_;
  Vector j_, tj_, e_, q_, d_;
};

}  // namespace

MdpSolution ValueIterationGraphBlas(const FactoredMdp& mdp, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MdpSolution sol;
  sol.method = "value iteration (GraphBLAS)";
  const int threads = ResolveThreads(options.num_threads);
  sol.num_threads = threads;
  const double gamma = Gamma(mdp);
  const int64_t n = mdp.num_states();
  const int64_t n_actions = mdp.num_actions();
  const int n_nodes = mdp.num_nodes;
  try {
    InitializeOnce();
    Check(GxB_Global_Option_set_INT32(GxB_GLOBAL_NTHREADS, threads), "thread setting");

    // The stationary matrices, once.
    Matrix k, w, g;
    {
      std::vector<GrB_Index> i, j;
      std::vector<double> x;
      const auto nnz =
          static_cast<std::size_t>(mdp.chain.nonZeros()) * static_cast<std::size_t>(n_nodes);
      i.reserve(nnz);
      j.reserve(nnz);
      x.reserve(nnz);
      for (int s = 0; s < mdp.num_chain_states(); ++s) {
        for (MarkovChain::Matrix::InnerIterator it(mdp.chain, s); it; ++it) {
          for (int node = 0; node < n_nodes; ++node) {
            i.push_back(static_cast<GrB_Index>(static_cast<int64_t>(n_nodes) * s + node));
            j.push_back(static_cast<GrB_Index>(static_cast<int64_t>(n_nodes) * it.col() + node));
            x.push_back(it.value());
          }
        }
      }
      Build(k, static_cast<GrB_Index>(n), static_cast<GrB_Index>(n), i, j, x);
      i.clear();
      j.clear();
      x.clear();
      for (int64_t st = 0; st < n; ++st) {
        const int64_t base = static_cast<int64_t>(n_nodes) * mdp.chain_state_of(st);
        for (int64_t a = mdp.action_begin[static_cast<std::size_t>(st)];
             a < mdp.action_begin[static_cast<std::size_t>(st) + 1]; ++a) {
          for (int64_t e = mdp.next_begin[static_cast<std::size_t>(a)];
               e < mdp.next_begin[static_cast<std::size_t>(a) + 1]; ++e) {
            i.push_back(static_cast<GrB_Index>(a));
            j.push_back(static_cast<GrB_Index>(base + mdp.next_node[static_cast<std::size_t>(e)]));
            x.push_back(gamma * mdp.next_weight[static_cast<std::size_t>(e)]);
          }
        }
      }
      Build(w, static_cast<GrB_Index>(n_actions), static_cast<GrB_Index>(n), i, j, x);
      i.clear();
      j.clear();
      x.clear();
      for (int64_t st = 0; st < n; ++st) {
        for (int64_t a = mdp.action_begin[static_cast<std::size_t>(st)];
             a < mdp.action_begin[static_cast<std::size_t>(st) + 1]; ++a) {
          i.push_back(static_cast<GrB_Index>(st));
          j.push_back(static_cast<GrB_Index>(a));
          x.push_back(mdp.action_cost[static_cast<std::size_t>(a)]);
        }
      }
      Build(g, static_cast<GrB_Index>(n), static_cast<GrB_Index>(n_actions), i, j, x);
    }

    GraphBlasBackend backend(k, w, g, static_cast<GrB_Index>(n), static_cast<GrB_Index>(n_actions),
                             StartValues(mdp, options));
    RunValueIteration(mdp, options, start, backend, &sol);

    sol.values = Eigen::VectorXd::Zero(n);
    std::vector<GrB_Index> index(static_cast<std::size_t>(n));
    std::vector<double> x(static_cast<std::size_t>(n));
    GrB_Index count = static_cast<GrB_Index>(n);
    Check(GrB_Vector_extractTuples_FP64(index.data(), x.data(), &count, backend.values().v),
          "extraction");
    for (GrB_Index t = 0; t < count; ++t) sol.values(static_cast<Eigen::Index>(index[t])) = x[t];
  } catch (const GraphBlasError& err) {
    sol.status = err.info() == GrB_OUT_OF_MEMORY ? Status::kTooLarge : Status::kInvalidInput;
    sol.message = err.what();
    sol.seconds = SecondsSince(start);
    return sol;
  }
  SetGreedyPolicy(mdp, threads, &sol);
  sol.seconds = SecondsSince(start);
  return sol;
}

}  // namespace dpem::sdp::detail

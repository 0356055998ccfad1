#include "thermal/cvode_solver.hpp"

#include "core/errors.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace abrade::thermal {

namespace {
// RAII deleters for the C handles.
struct ContextDeleter {
    void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MemoryDeleter {
    void operator()(void* mem) const { CVodeFree(&mem); }
};
struct SolverDeleter {
    void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MemoryPtr = std::unique_ptr<void, MemoryDeleter>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
} // namespace

struct CvodeSolver::Impl {
    explicit Impl(const ThermalNetwork& network) : net(network) {}
    const ThermalNetwork& net;
    ContextPtr ctx;
    VectorPtr y;
    VectorPtr books; ///< the quadratures (book rates integrated since the last (re)init)
    MemoryPtr mem;
    MatrixPtr jac; ///< KLU only; declared before ls, so the solver goes first
    SolverPtr ls;
    std::vector<double> pdiag; ///< 1 - gamma J_ii
    std::string last_error;
    std::vector<Index> rows, cols; ///< KLU: the pattern the symbolic analysis is for
    std::vector<Index> new_rows, new_cols;
    std::vector<double> vals;

    // KLU: assemble J at y into the sparse matrix; a changed pattern (contacts)
    // reallocates it and asks KLU for a new symbolic analysis.
    static int jacobian(sunrealtype, N_Vector y, N_Vector, SUNMatrix a, void* data, N_Vector,
                        N_Vector, N_Vector) {
        auto* self = static_cast<Impl*>(data);
        self->net.jacobian(N_VGetArrayPointer(y), self->new_rows, self->new_cols, self->vals);
        const auto nnz = static_cast<sunindextype>(self->vals.size());
        if (self->new_rows != self->rows || self->new_cols != self->cols) {
            if (SM_NNZ_S(a) < nnz && SUNSparseMatrix_Reallocate(a, nnz) != 0) return -1;
            if (!self->rows.empty() &&
                SUNLinSol_KLUReInit(self->ls.get(), a, SM_NNZ_S(a), SUNKLU_REINIT_PARTIAL) != 0)
                return -1;
            self->rows.swap(self->new_rows);
            self->cols.swap(self->new_cols);
        }
        std::copy(self->rows.begin(), self->rows.end(), SM_INDEXPTRS_S(a));
        std::copy(self->cols.begin(), self->cols.end(), SM_INDEXVALS_S(a));
        std::copy(self->vals.begin(), self->vals.end(), SM_DATA_S(a));
        std::fill(SM_DATA_S(a) + nnz, SM_DATA_S(a) + SM_NNZ_S(a), 0.0);
        std::fill(SM_INDEXVALS_S(a) + nnz, SM_INDEXVALS_S(a) + SM_NNZ_S(a), 0);
        return 0;
    }

    static int rhs(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
        auto* self = static_cast<Impl*>(data);
        self->net.rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        return 0;
    }
    static int book_rates(sunrealtype, N_Vector y, N_Vector rate, void* data) {
        auto* self = static_cast<Impl*>(data);
        self->net.book_rates(N_VGetArrayPointer(y), N_VGetArrayPointer(rate));
        return 0;
    }
    static int psetup(sunrealtype, N_Vector y, N_Vector, sunbooleantype, sunbooleantype* jcur,
                      sunrealtype gamma, void* data) {
        auto* self = static_cast<Impl*>(data);
        self->net.jacobian_diagonal(N_VGetArrayPointer(y), self->pdiag.data());
        for (double& d : self->pdiag)
            d = 1.0 - gamma * d;
        *jcur = SUNTRUE;
        return 0;
    }
    static int psolve(sunrealtype, N_Vector, N_Vector, N_Vector r, N_Vector z, sunrealtype,
                      sunrealtype, int, void* data) {
        auto* self = static_cast<Impl*>(data);
        const double* rv = N_VGetArrayPointer(r);
        double* zv = N_VGetArrayPointer(z);
        for (size_t i = 0; i < self->pdiag.size(); ++i)
            zv[i] = rv[i] / self->pdiag[i];
        return 0;
    }
    static void on_error(int code, const char* module, const char* function, char* msg,
                         void* data) {
        auto* self = static_cast<Impl*>(data);
        std::ostringstream os;
        os << module << "/" << function << " (" << code << "): " << msg;
        self->last_error = os.str();
    }
    void check(int flag, const char* what) const {
        if (flag < 0)
            throw NumericalError(std::string("CVODE ") + what +
                                 " failed: " + CVodeGetReturnFlagName(flag));
    }
};

CvodeSolver::CvodeSolver(const ThermalNetwork& network, std::vector<double> initial, double t0,
                         const CvodeSettings& s)
    : impl_(std::make_unique<Impl>(network)), t_(std::move(initial)), time_(t0) {
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0) throw NumericalError("SUNContext_Create failed");
    impl_->ctx.reset(ctx);
    const auto n = static_cast<sunindextype>(t_.size());
    impl_->y.reset(N_VNew_Serial(n, ctx));
    std::copy(t_.begin(), t_.end(), N_VGetArrayPointer(impl_->y.get()));
    impl_->mem.reset(CVodeCreate(CV_BDF, ctx));
    if (!impl_->mem) throw NumericalError("CVodeCreate failed");
    void* mem = impl_->mem.get();
    impl_->check(CVodeSetErrHandlerFn(mem, Impl::on_error, impl_.get()), "error handler");
    impl_->check(CVodeInit(mem, Impl::rhs, t0, impl_->y.get()), "init");
    impl_->check(CVodeSStolerances(mem, s.rtol, s.atol), "tolerances");
    impl_->check(CVodeSetUserData(mem, impl_.get()), "user data");
    impl_->check(CVodeSetMaxNumSteps(mem, s.max_steps), "max steps");
    impl_->books.reset(N_VNew_Serial(ThermalNetwork::kBooks, ctx));
    N_VConst(0.0, impl_->books.get());
    impl_->check(CVodeQuadInit(mem, Impl::book_rates, impl_->books.get()), "quadrature init");
    if (s.linear_solver == LinearSolver::Klu) {
        network.jacobian(t_.data(), impl_->rows, impl_->cols, impl_->vals);
        impl_->jac.reset(
            SUNSparseMatrix(n, n, static_cast<sunindextype>(impl_->vals.size()), CSR_MAT, ctx));
        if (!impl_->jac) throw NumericalError("SUNSparseMatrix failed");
        impl_->ls.reset(SUNLinSol_KLU(impl_->y.get(), impl_->jac.get(), ctx));
        if (!impl_->ls) throw NumericalError("SUNLinSol_KLU failed");
        // AMD: the conduction pattern is symmetric (measured on the 2D disk: AMD 1.1 s,
        // COLAMD, KLU's default, 2.6 s, natural order 4.4 s).
        impl_->check(SUNLinSol_KLUSetOrdering(impl_->ls.get(), 0), "KLU ordering");
        impl_->check(CVodeSetLinearSolver(mem, impl_->ls.get(), impl_->jac.get()), "linear solver");
        impl_->check(CVodeSetJacFn(mem, Impl::jacobian), "Jacobian");
    } else {
        impl_->ls.reset(SUNLinSol_SPGMR(impl_->y.get(), SUN_PREC_LEFT, 0, ctx));
        impl_->check(CVodeSetLinearSolver(mem, impl_->ls.get(), nullptr), "linear solver");
        impl_->check(CVodeSetPreconditioner(mem, Impl::psetup, Impl::psolve), "preconditioner");
        impl_->pdiag.assign(t_.size(), 1.0);
    }
}

CvodeSolver::~CvodeSolver() = default;

void CvodeSolver::advance(double t_out) {
    if (t_out <= time_) return;
    sunrealtype reached = time_;
    const int flag = CVode(impl_->mem.get(), t_out, impl_->y.get(), &reached, CV_NORMAL);
    counted_ = false; // CVode reset the counters on its first call after a reinit
    if (flag < 0) {
        std::ostringstream os;
        os << "CVODE failed at t = " << reached << " s (aiming for " << t_out
           << " s): " << CVodeGetReturnFlagName(flag);
        if (!impl_->last_error.empty()) os << "; " << impl_->last_error;
        throw NumericalError(os.str());
    }
    const double* y = N_VGetArrayPointer(impl_->y.get());
    std::copy(y, y + t_.size(), t_.begin());
    sunrealtype at = reached;
    impl_->check(CVodeGetQuad(impl_->mem.get(), &at, impl_->books.get()), "quadratures");
    const double* q = N_VGetArrayPointer(impl_->books.get());
    std::copy(q, q + ThermalNetwork::kBooks, books_now_.begin());
    for (size_t i = 0; i < t_.size(); ++i)
        if (!std::isfinite(t_[i])) {
            std::ostringstream os;
            os << "temperature of element " << i << " is " << t_[i] << " at t = " << reached
               << " s";
            throw NumericalError(os.str());
        }
    time_ = reached;
}

void CvodeSolver::reinit() {
    before_reinit_ = stats();
    counted_ = true;
    impl_->check(CVodeReInit(impl_->mem.get(), time_, impl_->y.get()), "reinit");
    for (size_t b = 0; b < books_now_.size(); ++b)
        books_before_[b] += books_now_[b];
    books_now_ = {};
    N_VConst(0.0, impl_->books.get());
    impl_->check(CVodeQuadReInit(impl_->mem.get(), impl_->books.get()), "quadrature reinit");
}

Books CvodeSolver::books() const {
    Books b{};
    for (size_t k = 0; k < b.size(); ++k)
        b[k] = books_before_[k] + books_now_[k];
    return b;
}

SolverStats CvodeSolver::stats() const {
    if (counted_) return before_reinit_;
    void* mem = impl_->mem.get();
    SolverStats s;
    CVodeGetNumSteps(mem, &s.steps);
    CVodeGetNumRhsEvals(mem, &s.rhs_evals);
    CVodeGetNumLinIters(mem, &s.linear_iterations);
    CVodeGetNumPrecEvals(mem, &s.preconditioner_setups);
    CVodeGetNumErrTestFails(mem, &s.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures);
    CVodeGetNumJtimesEvals(mem, &s.jtimes_evals);
    s += before_reinit_;
    return s;
}

void CvodeSolver::add_prior_stats(const SolverStats& p) {
    before_reinit_ += p;
}

} // namespace abrade::thermal

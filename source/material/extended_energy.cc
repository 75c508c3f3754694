#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/material/extended_energy.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace InvertibleElasticity
{
  namespace Material
  {
    namespace
    {
      template <int dim>
      inline double
      product(const Tensor<1, dim> &sigma)
      {
        double J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        return J;
      }

      /**
       * The pair quotients of an extended energy from its gradient G:
       * m = (G_i - G_j)/(sigma_i - sigma_j) and p = (G_i + G_j)/(sigma_i +
       * sigma_j). For nearly equal stretches, m is the mean of H_ii - H_ij
       * along the segment from sigma to its (i, j)-swapped image (the
       * energy is symmetric), taken at the midpoint: exact to
       * O((sigma_i - sigma_j)^2) instead of losing digits to cancellation.
       */
      template <int dim, typename HessianAt>
      void
      quotients_from_gradient(const Tensor<1, dim> &sigma,
                              const Tensor<1, dim> &G,
                              const HessianAt      &hessian_at,
                              std::array<double, n_stretch_pairs<dim>> &m,
                              std::array<double, n_stretch_pairs<dim>> &p)
      {
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto         ij = stretch_pair<dim>(k);
            const unsigned int i = ij[0], j = ij[1];
            const double       difference = sigma[i] - sigma[j];
            const double       scale =
              std::max(1., std::abs(sigma[i]) + std::abs(sigma[j]));
            if (std::abs(difference) > 1e-4 * scale)
              m[k] = (G[i] - G[j]) / difference;
            else
              {
                Tensor<1, dim> midpoint = sigma;
                midpoint[i] = midpoint[j] = 0.5 * (sigma[i] + sigma[j]);
                const Tensor<2, dim> H    = hessian_at(midpoint);
                m[k]                      = H[i][i] - H[i][j];
              }
            p[k] = (G[i] + G[j]) * clamped_inverse_sum(sigma[i], sigma[j]);
          }
      }

      /// A derivative of order |indices| <= 4 from the tensors.
      template <int dim>
      double
      partial(const PrincipalDerivativeTensors<dim> &D,
              const std::vector<unsigned int>       &indices)
      {
        switch (indices.size())
          {
            case 0:
              return D.psi;
            case 1:
              return D.gradient[indices[0]];
            case 2:
              return D.hessian[indices[0]][indices[1]];
            case 3:
              return D.third[indices[0]][indices[1]][indices[2]];
            case 4:
              return D.fourth[indices[0]][indices[1]][indices[2]][indices[3]];
            default:
              throw InternalError("derivative of order > 4 requested");
          }
      }
    } // namespace



    // ------------------------- shared parts --------------------------------

    template <int dim>
    ExtendedEnergy<dim>::ExtendedEnergy(
      std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
      const double                                       threshold)
      : base(std::move(base))
      , epsilon(threshold)
    {}



    template <int dim>
    std::string
    ExtendedEnergy<dim>::domain_description() const
    {
      return "every F";
    }



    template <int dim>
    double
    ExtendedEnergy<dim>::energy(const Tensor<1, dim> &sigma) const
    {
      if (!is_extended(sigma))
        return base->energy(sigma);
      double         psi;
      Tensor<1, dim> G;
      Tensor<2, dim> H;
      extended(sigma, psi, G, H);
      return psi;
    }



    template <int dim>
    Tensor<2, dim>
    ExtendedEnergy<dim>::hessian(const Tensor<1, dim> &sigma) const
    {
      if (!is_extended(sigma))
        {
          PrincipalStretchDerivatives<dim> d;
          base->evaluate(sigma, d);
          return Tensor<2, dim>(d.hessian);
        }
      double         psi;
      Tensor<1, dim> G;
      Tensor<2, dim> H;
      extended(sigma, psi, G, H);
      return H;
    }



    template <int dim>
    void
    ExtendedEnergy<dim>::evaluate(const Tensor<1, dim>             &sigma,
                                  PrincipalStretchDerivatives<dim> &d) const
    {
      if (!is_extended(sigma))
        {
          base->evaluate(sigma, d);
          return;
        }
      Tensor<2, dim> H;
      d.has_energy = true;
      extended(sigma, d.psi, d.gradient, H);
      d.hessian = symmetrize(H);
      quotients_from_gradient<dim>(
        sigma,
        d.gradient,
        [this](const Tensor<1, dim> &s) { return hessian(s); },
        d.difference_quotient,
        d.sum_quotient);
    }



    // ------------------------------ C1 -----------------------------------

    template <int dim>
    ExtendedEnergyC1<dim>::ExtendedEnergyC1(
      std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
      const double                                       threshold,
      const double                                       stiffness)
      : ExtendedEnergy<dim>(std::move(base), threshold)
      , k(stiffness)
    {}



    template <int dim>
    bool
    ExtendedEnergyC1<dim>::is_extended(const Tensor<1, dim> &sigma) const
    {
      for (unsigned int i = 0; i < dim; ++i)
        if (sigma[i] < this->epsilon)
          return true;
      return false;
    }



    template <int dim>
    void
    ExtendedEnergyC1<dim>::extended(const Tensor<1, dim> &sigma,
                                    double               &psi,
                                    Tensor<1, dim>       &G,
                                    Tensor<2, dim>       &H) const
    {
      unsigned int   clamped = 0, n_clamped = 0;
      Tensor<1, dim> sigma_c = sigma, delta;
      for (unsigned int i = 0; i < dim; ++i)
        if (sigma[i] < this->epsilon)
          {
            clamped |= (1u << i);
            ++n_clamped;
            sigma_c[i] = this->epsilon;
            delta[i]   = sigma[i] - this->epsilon;
          }
      PrincipalDerivativeTensors<dim> D;
      this->base->derivative_tensors(sigma_c, n_clamped + 2 <= 3 ? 3 : 4, D);

      // Sum over the subsets T of the clamped set S (bit masks).
      const auto product_of_deltas = [&](const unsigned int T) {
        double product = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          if (T & (1u << i))
            product *= delta[i];
        return product;
      };
      const auto indices_of = [&](const unsigned int T) {
        std::vector<unsigned int> indices;
        for (unsigned int i = 0; i < dim; ++i)
          if (T & (1u << i))
            indices.push_back(i);
        return indices;
      };
      const auto is_subset = [](const unsigned int T, const unsigned int S) {
        return (T & ~S) == 0u;
      };

      psi = 0.;
      G   = Tensor<1, dim>();
      H   = Tensor<2, dim>();
      for (unsigned int T = 0; T < (1u << dim); ++T)
        {
          if (!is_subset(T, clamped))
            continue;
          const auto indices = indices_of(T);
          psi += partial(D, indices) * product_of_deltas(T);
          for (unsigned int a = 0; a < dim; ++a)
            {
              const unsigned int bit_a = 1u << a;
              // dPsi/dsigma_a: a free stretch differentiates the coefficient,
              // a clamped one the product of the deltas.
              if (!(clamped & bit_a))
                {
                  auto with_a = indices;
                  with_a.push_back(a);
                  G[a] += partial(D, with_a) * product_of_deltas(T);
                }
              else if (T & bit_a)
                G[a] += partial(D, indices) * product_of_deltas(T & ~bit_a);

              for (unsigned int b = 0; b < dim; ++b)
                {
                  const unsigned int bit_b  = 1u << b;
                  const bool         a_free = !(clamped & bit_a);
                  const bool         b_free = !(clamped & bit_b);
                  if (a_free && b_free)
                    {
                      auto with_ab = indices;
                      with_ab.push_back(a);
                      with_ab.push_back(b);
                      H[a][b] += partial(D, with_ab) * product_of_deltas(T);
                    }
                  else if (a_free != b_free)
                    {
                      const unsigned int free  = a_free ? a : b;
                      const unsigned int bit_c = a_free ? bit_b : bit_a;
                      if (T & bit_c)
                        {
                          auto with_free = indices;
                          with_free.push_back(free);
                          H[a][b] += partial(D, with_free) *
                                     product_of_deltas(T & ~bit_c);
                        }
                    }
                  else if (a != b && (T & bit_a) && (T & bit_b))
                    H[a][b] += partial(D, indices) *
                               product_of_deltas(T & ~bit_a & ~bit_b);
                }
            }
        }
      for (unsigned int i = 0; i < dim; ++i)
        if (clamped & (1u << i))
          {
            psi += 0.5 * k * delta[i] * delta[i];
            G[i] += k * delta[i];
            H[i][i] += k;
          }
    }



    template <int dim>
    bool
    ExtendedEnergyC1<dim>::evaluate_without_svd(const Tensor<2, dim> &F,
                                                const double smallest_stretch,
                                                double      &J,
                                                double      &psi,
                                                Tensor<2, dim> &P,
                                                Tensor<4, dim> *dPdF) const
    {
      // The box form applies the base model where every stretch is at
      // least this->epsilon.
      return this->base->evaluate_without_svd(
        F, std::max(smallest_stretch, this->epsilon), J, psi, P, dPdF);
    }



    // ------------------------------ C2 -----------------------------------

    template <int dim>
    double
    threshold_surface_parameter(const Tensor<1, dim> &sigma,
                                const double          epsilon)
    {
      // P(s) = prod (1 + s d_i) = 1 + e1 s + e2 s^2 + e3 s^3.
      Tensor<1, dim> d;
      for (unsigned int i = 0; i < dim; ++i)
        d[i] = sigma[i] - 1.;
      const double e1 = (dim == 2 ? d[0] + d[1] : d[0] + d[1] + d[2]);
      const double e2 =
        (dim == 2 ? d[0] * d[1] : d[0] * d[1] + d[0] * d[2] + d[1] * d[2]);
      const double e3 = (dim == 2 ? 0. : d[0] * d[1] * d[2]);
      const auto   f  = [&](const double s) {
        return 1. + s * (e1 + s * (e2 + s * e3)) - epsilon;
      };
      const auto df = [&](const double s) {
        return e1 + s * (2. * e2 + 3. * s * e3);
      };

      // f is monotone between its critical points: the first subinterval
      // of [0, 1] split at them on which f changes sign holds the root.
      std::vector<double> points = {0.};
      if (std::abs(e3) > 0)
        {
          const double a = 3. * e3, b = 2. * e2, c = e1;
          const double discriminant = b * b - 4. * a * c;
          if (discriminant >= 0)
            {
              const double root = std::sqrt(discriminant);
              const double q    = -0.5 * (b + (b >= 0 ? root : -root));
              for (const double x : {q / a, (q != 0 ? c / q : q / a)})
                if (x > 0 && x < 1)
                  points.push_back(x);
            }
        }
      else if (std::abs(e2) > 0)
        {
          const double x = -e1 / (2. * e2);
          if (x > 0 && x < 1)
            points.push_back(x);
        }
      points.push_back(1.);
      std::sort(points.begin(), points.end());

      for (unsigned int n = 0; n + 1 < points.size(); ++n)
        {
          double lo = points[n], hi = points[n + 1];
          double f_lo = f(lo), f_hi = f(hi);
          if (f_lo == 0.)
            return lo;
          if ((f_lo > 0) == (f_hi > 0) && f_hi != 0.)
            continue;
          // Safeguarded Newton on a monotone bracket.
          double s = 0.5 * (lo + hi);
          for (unsigned int iteration = 0; iteration < 100; ++iteration)
            {
              const double value = f(s);
              if (value == 0.)
                return s;
              if ((value > 0) == (f_lo > 0))
                lo = s;
              else
                hi = s;
              const double slope = df(s);
              double       next  = (slope != 0. ? s - value / slope : lo);
              if (!(next > lo && next < hi))
                next = 0.5 * (lo + hi);
              if (std::abs(next - s) <=
                  4 * std::numeric_limits<double>::epsilon())
                return next;
              s = next;
            }
          return s;
        }
      // Not reached when J(sigma) < epsilon < 1: f(0) > 0 > f(1).
      return 1.;
    }



    template <int dim>
    ExtendedEnergyC2<dim>::ExtendedEnergyC2(
      std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
      const double                                       threshold)
      : ExtendedEnergy<dim>(std::move(base), threshold)
    {}



    template <int dim>
    bool
    ExtendedEnergyC2<dim>::is_extended(const Tensor<1, dim> &sigma) const
    {
      return product(sigma) < this->epsilon;
    }



    template <int dim>
    void
    ExtendedEnergyC2<dim>::extended(const Tensor<1, dim> &sigma,
                                    double               &psi,
                                    Tensor<1, dim>       &G,
                                    Tensor<2, dim>       &Hess) const
    {
      const double   s = threshold_surface_parameter(sigma, this->epsilon);
      Tensor<1, dim> d, q, w, a;
      for (unsigned int i = 0; i < dim; ++i)
        {
          d[i] = sigma[i] - 1.;
          q[i] = 1. + s * d[i];
          w[i] = sigma[i] - q[i];
          a[i] = q[i];
        }
      PrincipalDerivativeTensors<dim> D;
      this->base->derivative_tensors(q, 4, D);

      // Implicit derivatives of s from P(s, d) = prod_i (1 + s d_i) = eps,
      // with a_i = 1 + s d_i (products over empty sets are 1).
      const auto product_except = [&](const int skip1, const int skip2) {
        double product = 1.;
        for (int k = 0; k < dim; ++k)
          if (k != skip1 && k != skip2)
            product *= a[k];
        return product;
      };
      double P_s = 0., P_ss = 0.;
      for (int i = 0; i < dim; ++i)
        {
          P_s += d[i] * product_except(i, -1);
          for (int j = 0; j < dim; ++j)
            if (j != i)
              P_ss += d[i] * d[j] * product_except(i, j);
        }
      Tensor<1, dim> P_d, P_ds, s_d;
      Tensor<2, dim> P_dd, s_dd;
      for (int i = 0; i < dim; ++i)
        {
          P_d[i]  = s * product_except(i, -1);
          P_ds[i] = product_except(i, -1);
          for (int j = 0; j < dim; ++j)
            if (j != i)
              {
                P_ds[i] += s * d[j] * product_except(i, j);
                P_dd[i][j] = s * s * product_except(i, j);
              }
        }
      // P_s < 0 where the ray crosses the surface from J > eps; it vanishes
      // only where the ray touches the surface tangentially.
      const double inv_P_s =
        1. / (std::abs(P_s) > 1e-300 ? P_s : (P_s >= 0 ? 1e-300 : -1e-300));
      for (unsigned int i = 0; i < dim; ++i)
        s_d[i] = -P_d[i] * inv_P_s;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          s_dd[i][j] = -(P_dd[i][j] + P_ds[i] * s_d[j] + P_ds[j] * s_d[i] +
                         P_ss * s_d[i] * s_d[j]) *
                       inv_P_s;

      // J_q = dq/dsigma = s I + d (grad s)^T.
      Tensor<2, dim> Jq;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          Jq[i][j] = (i == j ? s : 0.) + d[i] * s_d[j];

      // T[w], T[w, w], Q[w, w].
      Tensor<2, dim> Tw, Qww;
      Tensor<1, dim> Tww;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            {
              Tw[i][j] += D.third[i][j][k] * w[k];
              for (unsigned int l = 0; l < dim; ++l)
                Qww[i][j] += D.fourth[i][j][k][l] * w[k] * w[l];
            }
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          Tww[i] += Tw[i][j] * w[j];

      // Psi = Psi(q) + g.w + w^T H w / 2;
      // G = g + H w + J_q^T T[w, w] / 2;
      // Hess = H + T[w] J_q + J_q^T T[w] - J_q^T T[w] J_q
      //        + J_q^T Q[w, w] J_q / 2
      //        + (t (grad s)^T + (grad s) t^T + (d.t) grad grad s) / 2,
      // t = T[w, w]. (The terms with H w cancel against those of the
      // moving expansion point.)
      const Tensor<1, dim> Hw  = D.hessian * w;
      psi                      = D.psi + D.gradient * w + 0.5 * (w * Hw);
      G                        = D.gradient + Hw + 0.5 * (transpose(Jq) * Tww);
      const Tensor<2, dim> TwJ = Tw * Jq;
      Hess = D.hessian + TwJ + transpose(TwJ) - transpose(Jq) * TwJ +
             0.5 * (transpose(Jq) * Qww * Jq) +
             0.5 * (outer_product(Tww, s_d) + outer_product(s_d, Tww) +
                    (d * Tww) * s_dd);
    }



    template <int dim>
    bool
    ExtendedEnergyC2<dim>::evaluate_without_svd(const Tensor<2, dim> &F,
                                                const double smallest_stretch,
                                                double      &J,
                                                double      &psi,
                                                Tensor<2, dim> &P,
                                                Tensor<4, dim> *dPdF) const
    {
      if (!(determinant(F) >= this->epsilon))
        return false;
      return this->base->evaluate_without_svd(
        F, smallest_stretch, J, psi, P, dPdF);
    }



    // ------------------------------ IFE ----------------------------------

    template <int dim>
    StressExtensionIFE<dim>::StressExtensionIFE(
      std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
      const double                                       threshold)
      : base(std::move(base))
      , epsilon(threshold)
    {}



    template <int dim>
    std::string
    StressExtensionIFE<dim>::domain_description() const
    {
      return "every F (a stress only below J = threshold)";
    }



    template <int dim>
    double
    StressExtensionIFE<dim>::energy(const Tensor<1, dim> &sigma) const
    {
      return product(sigma) < epsilon ?
               std::numeric_limits<double>::quiet_NaN() :
               base->energy(sigma);
    }



    template <int dim>
    void
    StressExtensionIFE<dim>::evaluate(const Tensor<1, dim>             &sigma,
                                      PrincipalStretchDerivatives<dim> &d) const
    {
      if (!(product(sigma) < epsilon))
        {
          base->evaluate(sigma, d);
          return;
        }
      const double   s = threshold_surface_parameter(sigma, epsilon);
      Tensor<1, dim> q;
      for (unsigned int i = 0; i < dim; ++i)
        q[i] = 1. + s * (sigma[i] - 1.);
      // Everything at the clamped point q, the stress extrapolated linearly.
      base->evaluate(q, d);
      d.gradient += Tensor<2, dim>(d.hessian) * (sigma - q);
      d.has_energy = false;
      d.psi        = std::numeric_limits<double>::quiet_NaN();
    }



    template <int dim>
    bool
    StressExtensionIFE<dim>::evaluate_without_svd(const Tensor<2, dim> &F,
                                                  const double smallest_stretch,
                                                  double      &J,
                                                  double      &psi,
                                                  Tensor<2, dim> &P,
                                                  Tensor<4, dim> *dPdF) const
    {
      if (!(determinant(F) >= epsilon))
        return false;
      return base->evaluate_without_svd(F, smallest_stretch, J, psi, P, dPdF);
    }



    template class ExtendedEnergy<2>;
    template class ExtendedEnergy<3>;
    template class ExtendedEnergyC1<2>;
    template class ExtendedEnergyC1<3>;
    template class ExtendedEnergyC2<2>;
    template class ExtendedEnergyC2<3>;
    template class StressExtensionIFE<2>;
    template class StressExtensionIFE<3>;
    template double
    threshold_surface_parameter(const Tensor<1, 2> &, const double);
    template double
    threshold_surface_parameter(const Tensor<1, 3> &, const double);
  } // namespace Material
} // namespace InvertibleElasticity

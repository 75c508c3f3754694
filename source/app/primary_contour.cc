#include <invertible_elasticity/app/primary_contour.h>
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/resources.h>
#include <invertible_elasticity/kinematics/signed_svd.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <vector>

extern char **environ;

namespace InvertibleElasticity
{
  namespace App
  {
    namespace
    {
      /// One grid point of the contour analysis.
      template <int dim>
      struct GridPoint
      {
        Tensor<1, dim> sigma, g, v;
        double         v_dot_g  = std::numeric_limits<double>::quiet_NaN();
        bool           valid    = false; // reachable under the sign convention
        bool           inverted = false; // J < 0
        /// The energy is defined here but its derivatives are not finite.
        bool overflow = false;
      };

      /**
       * Map sigma to the sign convention's canonical form c (|c| sorted
       * decreasingly, at most the last negative): sigma_i = f_i c_{k_i}
       * with an even number of sign flips, so both describe the same F.
       */
      template <int dim>
      void
      canonical_form(const Tensor<1, dim>          &sigma,
                     Tensor<1, dim>                &c,
                     std::array<unsigned int, dim> &k,
                     std::array<double, dim>       &f)
      {
        std::array<unsigned int, dim> order;
        std::iota(order.begin(), order.end(), 0u);
        std::stable_sort(order.begin(),
                         order.end(),
                         [&](unsigned a, unsigned b) {
                           return std::abs(sigma[a]) > std::abs(sigma[b]);
                         });
        unsigned int n_negative = 0;
        for (unsigned int position = 0; position < dim; ++position)
          {
            const unsigned int i = order[position];
            k[i]                 = position;
            f[i]                 = (sigma[i] < 0 ? -1. : 1.);
            c[position]          = std::abs(sigma[i]);
            n_negative += (sigma[i] < 0);
          }
        if (n_negative % 2 == 1)
          {
            c[dim - 1]        = -c[dim - 1];
            f[order[dim - 1]] = -f[order[dim - 1]];
          }
      }

      template <int dim>
      bool
      is_valid(const Tensor<1, dim> &sigma)
      {
        // At most one negative stretch, and it of the smallest magnitude;
        // strictly (beyond the grid's round-off), so that the kink itself
        // counts as outside.
        unsigned int n_negative = 0;
        double       negative = 0, smallest_positive = 1e300;
        for (unsigned int i = 0; i < dim; ++i)
          if (sigma[i] < 0)
            {
              ++n_negative;
              negative = -sigma[i];
            }
          else
            smallest_positive = std::min(smallest_positive, sigma[i]);
        return n_negative == 0 ||
               (n_negative == 1 &&
                negative <
                  smallest_positive - 1e-10 * (1. + smallest_positive));
      }

      template <int dim>
      GridPoint<dim>
      analyse(const Material::PrincipalStretchEnergy<dim> &energy,
              const Tensor<1, dim>                        &sigma)
      {
        GridPoint<dim> point;
        point.sigma = sigma;
        double J    = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        point.inverted = (J < 0);
        point.valid    = is_valid<dim>(sigma);

        Tensor<1, dim>                c;
        std::array<unsigned int, dim> k;
        std::array<double, dim>       f;
        canonical_form<dim>(sigma, c, k, f);
        if (!energy.is_defined_at(c))
          return point;
        Material::PrincipalStretchDerivatives<dim> d;
        energy.evaluate(c, d);
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            if (!std::isfinite(d.gradient[i]) ||
                !std::isfinite(d.hessian[i][j]))
              point.overflow = true;
        if (point.overflow)
          return point;
        SymmetricTensor<2, dim> H;
        for (unsigned int i = 0; i < dim; ++i)
          {
            point.g[i] = f[i] * d.gradient[k[i]];
            for (unsigned int j = i; j < dim; ++j)
              H[i][j] = f[i] * f[j] * d.hessian[k[i]][k[j]];
          }
        Tensor<1, dim> lambda;
        Tensor<2, dim> Q;
        Kinematics::compute_symmetric_eigensystem(H, lambda, Q);
        unsigned int largest = 0;
        for (unsigned int n = 1; n < dim; ++n)
          if (std::abs(lambda[n]) > std::abs(lambda[largest]))
            largest = n;
        double along_diagonal = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            point.v[i] = Q[i][largest];
            along_diagonal += point.v[i];
          }
        // v is defined up to its sign: orient it along (1, ..., 1).
        if (along_diagonal < 0)
          point.v = -point.v;
        point.v_dot_g = point.v * point.g;
        return point;
      }

      template <int dim>
      int
      run(ParameterHandler &prm, std::ostream &out)
      {
        prm.enter_subsection("Material");
        Material::MaterialParameters material_parameters;
        material_parameters.parse_parameters(prm);
        const std::string extension_name = prm.get("Extension");
        const auto        material =
          Material::HyperelasticMaterial<dim>::create(material_parameters, prm);
        prm.leave_subsection();

        ContourParameters contour;
        contour.parse_parameters(prm);
        const double       lo     = contour.minimum_stretch;
        const double       hi     = contour.maximum_stretch;
        const unsigned int n      = contour.resolution;
        const double       slice  = contour.slice_stretch;
        const std::string &folder = contour.folder;
        const bool         plot   = contour.plot;

        // The grid file: at most about 10 bytes per number of a row (measured:
        // 81 bytes per row of 12 numbers in 3D at Resolution 4001).
        {
          const double bytes     = double(n) * n * (3. * dim + 3.) * 10.;
          const double available = Resources::available_disk(folder);
          if (bytes > available)
            throw InputError(
              "Primary contour/Resolution: a grid of " +
              Resources::format_count(double(n) * n) + " points writes about " +
              Resources::format_bytes(bytes) +
              " to grid.csv, and the disk of '" + folder + "' has " +
              Resources::format_bytes(available) + " free.");
          Resources::check_memory(double(n) * n * (3. * dim + 2.) * 8.,
                                  "Primary contour/Resolution: the grid");
        }
        const double                spacing = (hi - lo) / (n - 1);
        std::vector<GridPoint<dim>> grid(n * n);
        for (unsigned int j = 0; j < n; ++j)
          for (unsigned int i = 0; i < n; ++i)
            {
              Tensor<1, dim> sigma;
              sigma[dim - 2] = lo + i * spacing;
              sigma[dim - 1] = lo + j * spacing;
              if (dim == 3)
                sigma[0] = slice;
              grid[j * n + i] = analyse(material.get_energy(), sigma);
            }

        {
          unsigned int          n_overflow = 0;
          const GridPoint<dim> *first      = nullptr;
          for (const auto &p : grid)
            if (p.overflow)
              {
                ++n_overflow;
                if (first == nullptr)
                  first = &p;
              }
          const std::string energy_name =
            "Primary contour: the energy of Material/Model = " +
            material_parameters.model +
            (extension_name == "none" ? std::string() :
                                        " with Extension = " + extension_name);
          if (n_overflow > 0)
            {
              std::ostringstream where;
              where << "sigma = (";
              for (unsigned int i = 0; i < dim; ++i)
                where << (i > 0 ? ", " : "") << first->sigma[i];
              where << ")";
              throw InputError(
                energy_name +
                " is defined but its derivatives overflow a double at " +
                std::to_string(n_overflow) + " grid point(s), first at " +
                where.str() +
                "; check Material/Threshold and Young's modulus.");
            }
          unsigned int n_defined = 0;
          for (const auto &p : grid)
            n_defined += std::isfinite(p.v_dot_g);
          if (n_defined == 0)
            throw InputError(
              energy_name +
              " has no finite gradient and Hessian on any point of the "
              "grid" +
              (extension_name == "ife" ?
                 std::string(" (Extension = ife has no energy)") :
                 std::string(" (is J <= 0 on all of it? In 3D, check Primary "
                             "contour/Slice stretch)")) +
              ", so there is no contour to draw.");
        }

        // Marching squares on v.g, in cells whose corners are all defined
        // and whose eigenvectors agree in orientation (v is only defined up
        // to its sign).
        std::vector<std::array<Tensor<1, dim>, 2>> segments;
        for (unsigned int j = 0; j + 1 < n; ++j)
          for (unsigned int i = 0; i + 1 < n; ++i)
            {
              const std::array<const GridPoint<dim> *, 4> corner = {
                {&grid[j * n + i],
                 &grid[j * n + i + 1],
                 &grid[(j + 1) * n + i + 1],
                 &grid[(j + 1) * n + i]}};
              // Cells across the edge of the valid region straddle the kink
              // sigma_i + sigma_j = 0, where v.g flips sign without a
              // contour: they are left out.
              bool usable = true;
              for (unsigned int a = 0; a < 4; ++a)
                {
                  usable &= std::isfinite(corner[a]->v_dot_g) &&
                            (corner[a]->valid == corner[0]->valid);
                  for (unsigned int b = 0; b < 4 && usable; ++b)
                    usable &= (corner[a]->v * corner[b]->v > 0.5);
                }
              if (!usable)
                continue;
              std::vector<Tensor<1, dim>> crossings;
              for (unsigned int e = 0; e < 4; ++e)
                {
                  const auto  *p = corner[e], *q = corner[(e + 1) % 4];
                  const double a = p->v_dot_g, b = q->v_dot_g;
                  if ((a < 0) != (b < 0))
                    crossings.push_back(p->sigma +
                                        (a / (a - b)) * (q->sigma - p->sigma));
                }
              for (unsigned int c = 0; c + 1 < crossings.size(); c += 2)
                segments.push_back({{crossings[c], crossings[c + 1]}});
            }

        // Files: written under temporary names, then renamed, so that a
        // failed run leaves an earlier result intact.
        {
          std::error_code error;
          std::filesystem::create_directories(folder, error);
          if (error || !std::filesystem::is_directory(folder))
            throw OutputError("Primary contour/Output folder: cannot create "
                              "the folder '" +
                              folder + "'" +
                              (error ? ": " + error.message() : "") + ".");
        }
        const auto write = [&](const std::string &name, const auto &writer) {
          const std::string path      = folder + "/" + name,
                            temporary = path + ".tmp";
          std::ofstream file(temporary);
          if (!file)
            throw OutputError("Primary contour/Output folder: cannot write '" +
                              temporary + "'.");
          file << std::setprecision(10);
          writer(file);
          file.close();
          if (!file)
            {
              std::error_code ignored;
              std::filesystem::remove(temporary, ignored);
              throw OutputError("Primary contour/Output folder: writing '" +
                                temporary +
                                "' failed (disk full or file too large?).");
            }
          std::error_code error;
          std::filesystem::rename(temporary, path, error);
          if (error)
            throw OutputError("Primary contour/Output folder: cannot rename '" +
                              temporary + "' to '" + path +
                              "': " + error.message() + ".");
        };
        write("grid.csv", [&](std::ostream &file) {
          for (unsigned int i = 0; i < dim; ++i)
            file << "sigma_" << i + 1 << ",";
          for (unsigned int i = 0; i < dim; ++i)
            file << "g_" << i + 1 << ",";
          for (unsigned int i = 0; i < dim; ++i)
            file << "v_" << i + 1 << ",";
          file << "v_dot_g,valid,inverted\n";
          for (const auto &p : grid)
            {
              for (unsigned int i = 0; i < dim; ++i)
                file << p.sigma[i] << ",";
              for (unsigned int i = 0; i < dim; ++i)
                file << (std::isfinite(p.v_dot_g) ? p.g[i] : NAN) << ",";
              for (unsigned int i = 0; i < dim; ++i)
                file << (std::isfinite(p.v_dot_g) ? p.v[i] : NAN) << ",";
              file << p.v_dot_g << "," << p.valid << "," << p.inverted << "\n";
            }
        });
        write("contour.csv", [&](std::ostream &file) {
          file << "segment";
          for (unsigned int i = 0; i < dim; ++i)
            file << ",sigma_" << i + 1;
          file << "\n";
          for (unsigned int s = 0; s < segments.size(); ++s)
            for (const auto &x : segments[s])
              {
                file << s;
                for (unsigned int i = 0; i < dim; ++i)
                  file << "," << x[i];
                file << "\n";
              }
        });

        // Summary over the contour's points in the valid region.
        unsigned int        n_valid = 0, n_inverted = 0;
        std::vector<double> distance_from_J_1;
        double              J_min = 1e300, J_max = -1e300, max_trace = 0;
        for (const auto &segment : segments)
          for (const auto &x : segment)
            if (is_valid<dim>(x))
              {
                ++n_valid;
                double J = 1., trace = 0.;
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    J *= x[i];
                    trace += x[i] - 1.;
                  }
                J_min     = std::min(J_min, J);
                J_max     = std::max(J_max, J);
                max_trace = std::max(max_trace, std::abs(trace));
                n_inverted += (J < 0);
                distance_from_J_1.push_back(std::abs(J - 1.));
              }
        out << "primary contour of '" << material_parameters.model << "'"
            << (extension_name == "none" ? std::string() :
                                           " with extension " + extension_name)
            << " in " << dim << "D, " << n << " x " << n << " grid, spacing "
            << spacing << std::endl;
        out << "  " << segments.size() << " contour segments, " << n_valid
            << " of their end points in the valid region" << std::endl;
        if (n_valid > 0)
          {
            out << "  on the valid contour: J in [" << J_min << ", " << J_max
                << "], max |sum(sigma_i - 1)| / spacing = "
                << max_trace / spacing << std::endl;
            std::nth_element(distance_from_J_1.begin(),
                             distance_from_J_1.begin() +
                               distance_from_J_1.size() / 2,
                             distance_from_J_1.end());
            out << "  median |J - 1| on the valid contour: "
                << distance_from_J_1[distance_from_J_1.size() / 2] << std::endl;
            out << "  the contour enters the inverted region: "
                << (n_inverted > 0 ? "yes" : "no") << std::endl;
          }
        out << "  wrote " << folder << "/grid.csv and " << folder
            << "/contour.csv" << std::endl;

        if (plot)
          {
            // Run as an argument vector, never through a shell: the folder
            // name is the user's text ("--": even one starting with '-').
            const std::string script = INVERTIBLE_ELASTICITY_SOURCE_DIR
              "/scripts/plot_primary_contour.py";
            const std::string status =
              run_program({"/usr/bin/python3", script, "--", folder});
            if (!status.empty())
              throw InputError(
                "Primary contour/Plot: drawing with /usr/bin/python3 " +
                script + " failed (" + status +
                "; is python3-matplotlib installed? scripts/setup installs "
                "it; or set Plot = false).");
            out << "  wrote " << folder << "/primary_contour.png" << std::endl;
          }
        return 0;
      }
    } // namespace



    std::string
    run_program(const std::vector<std::string> &arguments)
    {
      std::vector<char *> argv;
      for (const auto &a : arguments)
        argv.push_back(const_cast<char *>(a.c_str()));
      argv.push_back(nullptr);
      pid_t     pid = 0;
      const int failed =
        posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
      if (failed != 0)
        return "cannot start it: " + std::string(std::strerror(failed));
      int status = 0;
      while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
          return "cannot wait for it: " + std::string(std::strerror(errno));
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return "";
      if (WIFEXITED(status))
        return "exit status " + std::to_string(WEXITSTATUS(status));
      return "killed by signal " + std::to_string(WTERMSIG(status));
    }



    void
    ContourParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Primary contour");
      prm.declare_entry("Minimum stretch",
                        "-1.5",
                        Patterns::Double(),
                        "Lower end of the plotted range of each principal "
                        "stretch (dimensionless).");
      prm.declare_entry("Maximum stretch",
                        "2.5",
                        Patterns::Double(),
                        "Upper end of the plotted range of each principal "
                        "stretch (dimensionless).");
      prm.declare_entry("Resolution",
                        "161",
                        Patterns::Integer(3, 4001),
                        "Number of grid points along each axis.");
      prm.declare_entry("Slice stretch",
                        "1.5",
                        Patterns::Double(),
                        "3D only: the value of sigma_1 on the plotted slice "
                        "(the paper's constraint planes, Fig. 3).");
      prm.declare_entry("Output folder",
                        "primary_contour",
                        Patterns::FileName(Patterns::FileName::output),
                        "Folder for grid.csv, contour.csv and "
                        "primary_contour.png; created if missing.");
      prm.declare_entry("Plot",
                        "true",
                        Patterns::Bool(),
                        "Whether to draw primary_contour.png with "
                        "scripts/plot_primary_contour.py (python3 with "
                        "matplotlib).");
      prm.leave_subsection();
    }



    void
    ContourParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Primary contour");
      minimum_stretch = prm.get_double("Minimum stretch");
      maximum_stretch = prm.get_double("Maximum stretch");
      resolution      = prm.get_integer("Resolution");
      slice_stretch   = prm.get_double("Slice stretch");
      folder          = prm.get("Output folder");
      plot            = prm.get_bool("Plot");
      prm.leave_subsection();
      if (!std::isfinite(minimum_stretch) || !std::isfinite(maximum_stretch) ||
          !std::isfinite(slice_stretch))
        throw InputError("Primary contour: Minimum stretch, Maximum "
                         "stretch and Slice stretch must be finite.");
      if (!(maximum_stretch > minimum_stretch))
        throw InputError("Primary contour/Maximum stretch: must exceed the "
                         "minimum stretch.");
      if (maximum_stretch - minimum_stretch > 1e6)
        throw InputError("Primary contour/Maximum stretch: the range of " +
                         std::to_string(maximum_stretch - minimum_stretch) +
                         " is wider than 1e6; the energy is not "
                         "representable over it.");
    }



    std::vector<std::string>
    ContourParameters::free_on_restart()
    {
      return {"Primary contour/"};
    }



    int
    run_primary_contour(const std::string &parameter_file, std::ostream &out)
    {
      ParameterHandler prm;
      read_parameter_file(prm, parameter_file);
      const int dim = prm.get_integer("Dimension");
      return dim == 2 ? run<2>(prm, out) : run<3>(prm, out);
    }
  } // namespace App
} // namespace InvertibleElasticity

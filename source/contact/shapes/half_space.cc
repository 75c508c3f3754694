// The half-space z < 0 of the obstacle's frame (y < 0 in 2D).

#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi = z: the solid is z < 0, the free side z > 0.
    template <int dim>
    class HalfSpace : public ShapeModel<HalfSpace<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "half-space";

      explicit HalfSpace(const ShapeSizes &)
      {}

      static std::vector<SizeEntry>
      size_entries(const unsigned int)
      {
        return {};
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        return y[dim - 1];
      }

      double
      size() const override
      {
        return 0.;
      }

      typename Shape<dim>::Symmetry
      symmetry() const override
      {
        return Shape<dim>::Symmetry::axis;
      }

      /// The solid is unbounded.
      std::vector<Point<dim>>
      core_points() const override
      {
        return {};
      }

      double
      thickness(const bool) const override
      {
        return std::numeric_limits<double>::infinity();
      }

      /// A square (a segment in 2D) of half-width @p extent about the foot
      /// of @p focus on the plane.
      SurfaceMesh<dim>
      surface(const Point<dim> &focus, const double extent) const override
      {
        SurfaceMesh<dim> mesh;
        const auto       add = [&](const Point<dim> &p) {
          mesh.points.push_back(p);
          return static_cast<unsigned int>(mesh.points.size() - 1);
        };
        Point<dim> c = focus;
        c[dim - 1]   = 0.;
        if (dim == 2)
          {
            Point<dim> a = c, b = c;
            a[0] -= extent;
            b[0] += extent;
            mesh.cells.push_back({{add(a), add(b)}});
            return mesh;
          }
        unsigned int corner[4];
        for (unsigned int k = 0; k < 4; ++k)
          {
            Point<dim> p = c;
            p[0] += (k == 1 || k == 2 ? extent : -extent);
            p[1 % dim] += (k >= 2 ? extent : -extent);
            corner[k] = add(p);
          }
        std::array<unsigned int, dim> t0, t1;
        t0[0] = corner[0], t0[1] = corner[1], t0[dim - 1] = corner[2];
        t1[0] = corner[0], t1[1] = corner[2], t1[dim - 1] = corner[3];
        mesh.cells.push_back(t0);
        mesh.cells.push_back(t1);
        return mesh;
      }

      /// The gap side z is linear along the segment: exact.
      bool
      feasible_step(const Point<dim> &,
                    const Tensor<1, dim> &e,
                    const double          side,
                    const double          g0,
                    const double          level,
                    double               &alpha) const override
      {
        const double slope = side * e[dim - 1];
        alpha = (slope >= 0. ? 1. : std::min(1., (level - g0) / slope));
        return true;
      }
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(HalfSpace,
                                         "half-space: z < 0 (y < 0 in 2D).")
  } // namespace Contact
} // namespace InvertibleElasticity

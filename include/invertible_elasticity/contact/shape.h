#ifndef invertible_elasticity_contact_shape_h
#define invertible_elasticity_contact_shape_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    using namespace dealii;

    /// A signed distance and its first and second derivatives.
    template <int dim>
    struct DistanceValue
    {
      double                  value = 0.;
      Tensor<1, dim>          gradient;
      SymmetricTensor<2, dim> hessian;
    };

    /// A drawing of an obstacle's surface: triangles in 3D, segments in
    /// 2D (dim point indices per cell).
    template <int dim>
    struct SurfaceMesh
    {
      std::vector<Point<dim>>                    points;
      std::vector<std::array<unsigned int, dim>> cells;
    };

    /**
     * One size entry of a shape in `subsection Contact/Obstacle k`: its
     * name, its declared default (@p default_2d: what that default stands
     * for in 2D, where it differs, e.g. "1, 1" for the three half sizes
     * "1, 1, 1"), the pattern of its text and its documentation. Shapes
     * that share an entry ("Radius") declare it alike.
     */
    struct SizeEntry
    {
      std::string                                  name;
      std::string                                  default_value;
      std::string                                  default_2d;
      std::shared_ptr<const Patterns::PatternBase> pattern;
      std::string                                  documentation;
    };

    /**
     * The sizes handed to a shape: the values of its size entries by name
     * (a number, or a list for "Half sizes"), and the path of the obstacle's
     * subsection ("Contact/Obstacle 2") that messages name.
     */
    class ShapeSizes
    {
    public:
      explicit ShapeSizes(const std::string &subsection = "Obstacle");

      /// Set the entry @p name.
      void
      set(const std::string &name, const std::vector<double> &values);
      void
      set(const std::string &name, const double value);

      /// The one value of @p name; InternalError if it is not set.
      double
      number(const std::string &name) const;

      /// The value of @p name, which must be positive and finite: else
      /// InputError "SUBSECTION/NAME: the NAME of a SHAPE must be positive
      /// and finite."
      double
      positive(const std::string &name, const std::string &shape) const;

      /// The values of @p name.
      const std::vector<double> &
      list(const std::string &name) const;

      /// "SUBSECTION/NAME", for messages.
      std::string
      path(const std::string &name) const;

      const std::string &
      subsection() const
      {
        return subsection_;
      }

    private:
      std::string                                subsection_;
      std::map<std::string, std::vector<double>> values;
    };

    /**
     * An analytic obstacle shape, given in its own frame, where the last
     * coordinate z is its axis and rho = |(y_0, ..., y_{d-2})| the distance
     * from that axis; in 2D the frame's (x, y) plane is the section of the
     * 3D shape through its axis (a sphere is a disc, a cylinder a
     * rectangle), unless the shape says otherwise.
     *
     * Each shape is one class in source/contact/shapes/, registered by name
     * with INVERTIBLE_ELASTICITY_REGISTER_SHAPE (shape.templates.h); it
     * declares its own size entries and checks them when it is made.
     */
    template <int dim>
    class Shape
    {
    public:
      /// The rotations about the frame's origin that map the shape onto
      /// itself: none, those about its axis z (the shapes of revolution,
      /// in 3D), or all (a sphere).
      enum class Symmetry
      {
        none,
        axis,
        centre
      };

      virtual ~Shape() = default;

      /// The name in parameter files ("sphere").
      virtual std::string
      name() const = 0;

      /**
       * The signed distance phi: negative inside the solid, positive
       * outside, |grad phi| = 1 wherever it is differentiable, and
       * 1-Lipschitz everywhere (the feasible step's conservative
       * advancement relies on it).
       */
      virtual double
      value(const Point<dim> &y) const = 0;

      /**
       * phi and its derivatives, those of the closed form by forward
       * automatic differentiation (Sacado), exact wherever phi is twice
       * differentiable. On the shape's singular sets (the centre of a
       * sphere, the medial surfaces inside a box) the derivatives of one
       * side are returned; those sets lie at a distance of the shape's
       * size from its surface, where no barrier is active.
       */
      virtual DistanceValue<dim>
      evaluate(const Point<dim> &y) const = 0;

      /// The nearest point of the surface, y - phi grad phi.
      Point<dim>
      closest_point(const Point<dim> &y) const;

      /// The largest of the sizes the shape uses (0 for a half-space): with
      /// the frame's distance from the origin, the scale of the gap's
      /// round-off.
      virtual double
      size() const = 0;

      virtual Symmetry
      symmetry() const
      {
        return Symmetry::none;
      }

      /**
       * Points deep in the solid, for a body outside of the shape, that no
       * boundary of a body can reach without having passed between its
       * nodes (see Obstacle::core_points()); none where the solid is
       * unbounded (a half-space).
       */
      virtual std::vector<Point<dim>>
      core_points() const = 0;

      /**
       * Half the thickness of the solid, the side the body does not live on
       * (@p body_outside: the shape's inside), where it is thinnest: a
       * point that an obstacle moving by less than this has pushed inside
       * it still has its nearest surface point on the side it came from.
       * Infinite where that solid is unbounded and its complement convex.
       */
      virtual double
      thickness(const bool body_outside) const = 0;

      /// The surface for the output, in the frame; an unbounded one is
      /// drawn to @p extent about the point nearest @p focus.
      virtual SurfaceMesh<dim>
      surface(const Point<dim> &focus, const double extent) const = 0;

      /**
       * The closed-form feasible step where the shape has one: the largest
       * @p alpha in [0, 1] such that side phi(y + a e) >= @p level for
       * every a in [0, alpha], where side phi(y) = @p g0 > @p level > 0.
       * Returns false where there is none (the obstacle then takes
       * conservative advancement).
       */
      virtual bool
      feasible_step(const Point<dim>     &y,
                    const Tensor<1, dim> &e,
                    const double          side,
                    const double          g0,
                    const double          level,
                    double               &alpha) const;
    };

    /**
     * The registry of obstacle shapes, filled at load time (as the
     * energies' registry): adding a shape is writing one file in
     * source/contact/shapes/.
     */
    namespace ShapeRegistry
    {
      template <int dim>
      using Factory =
        std::function<std::unique_ptr<Shape<dim>>(const ShapeSizes &)>;

      struct Entry
      {
        std::string name;
        /// One sentence for the Shape entry's documentation.
        std::string description;
        /// The size entries of the shape in 2D and in 3D.
        std::function<std::vector<SizeEntry>(const unsigned int)> sizes;
        Factory<2>                                                create_2d;
        Factory<3>                                                create_3d;
      };

      /// Register a shape; the name must be new. Returns true.
      bool
      register_shape(const Entry &entry);

      /// The registered shapes, sorted by name.
      std::vector<Entry>
      entries();

      /// "name1|name2|...", for Patterns::Selection.
      std::string
      selection_pattern();

      /// "name1, name2, ... or nameN", for messages.
      std::string
      name_list();

      /// The descriptions, one sentence per shape.
      std::string
      documentation();

      /// Every size entry of every shape, once each (the union), in the
      /// order of the shapes and their entries. InternalError if two
      /// shapes declare one entry differently.
      std::vector<SizeEntry>
      all_size_entries();

      /// The names of the size entries of @p shape in @p dim dimensions.
      std::vector<std::string>
      size_entries(const std::string &shape, const unsigned int dim);

      /// Make the shape @p name from @p sizes (all of its size entries
      /// set); throws InputError for an unknown name or sizes that make no
      /// shape, naming the entry.
      template <int dim>
      std::unique_ptr<Shape<dim>>
      create(const std::string &name, const ShapeSizes &sizes);
    } // namespace ShapeRegistry
  }   // namespace Contact
} // namespace InvertibleElasticity

#endif

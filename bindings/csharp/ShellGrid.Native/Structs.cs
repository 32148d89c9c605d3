// Blittable mirrors of the C ABI structs (include/shellgrid.h): same field order, types and names.
// Sizes and offsets are checked against the C compiler by bindings/csharp/run_tests.sh (layout drift test).
// Flags are int (int32_t), never bool. Every struct starts with struct_size, set by its sg_*_default filler.
using System;
using System.Runtime.InteropServices;

namespace ShellGrid.Native
{
    /// <summary>C <c>SgMeshInfo</c>: summary of a valid mesh, filled by <c>sg_mesh_validate</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct SgMeshInfo
    {
        /// <summary>sizeof(SgMeshInfo), set by sg_mesh_info_default.</summary>
        public uint struct_size;
        /// <summary>Number of boundary loops (outline + holes).</summary>
        public uint n_boundary_loops;
        /// <summary>Vertex count.</summary>
        public ulong n_vertices;
        /// <summary>Triangle count.</summary>
        public ulong n_faces;
        /// <summary>Unique edge count.</summary>
        public ulong n_edges;
        /// <summary>Boundary edge count.</summary>
        public ulong n_boundary_edges;
        /// <summary>Euler characteristic V - E + F.</summary>
        public long euler_characteristic;
        /// <summary>Genus from chi = 2 - 2g - b.</summary>
        public long genus;
        /// <summary>Total area, model units squared.</summary>
        public double area;
        /// <summary>Bounding box minimum corner (x, y, z), model units.</summary>
        public fixed double bbox_min[3];
        /// <summary>Bounding box maximum corner (x, y, z), model units.</summary>
        public fixed double bbox_max[3];
        /// <summary>Shortest edge, model units.</summary>
        public double edge_length_min;
        /// <summary>Mean edge length, model units.</summary>
        public double edge_length_mean;
        /// <summary>Longest edge, model units.</summary>
        public double edge_length_max;
    }

    /// <summary>C <c>SgBuiltinSurfaceInfo</c>: properties of a built-in roof.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgBuiltinSurfaceInfo
    {
        /// <summary>sizeof(SgBuiltinSurfaceInfo), set by sg_builtin_surface_info_default.</summary>
        public uint struct_size;
        /// <summary>Number of suggested support points.</summary>
        public uint n_supports;
        /// <summary>Vertex count of the input mesh.</summary>
        public ulong n_vertices;
        /// <summary>Triangle count of the input mesh.</summary>
        public ulong n_faces;
        /// <summary>One model unit in metres (0.001 for millimetres).</summary>
        public double model_unit_m;
        /// <summary>Suggested grid member length, model units.</summary>
        public double grid_length;
    }

    /// <summary>C <c>SgGeneInfo</c>: One gene's slider, filled by <c>sg_problem_gene_info</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgGeneInfo
    {
        /// <summary>Set to `sizeof(SgGeneInfo)`.</summary>
        public uint struct_size;
        /// <summary>`SG_GENE_REAL`, `SG_GENE_INTEGER` or `SG_GENE_CHOICE`.</summary>
        public int kind;
        /// <summary>Number of options of a choice gene (0 otherwise).</summary>
        public uint n_choices;
        /// <summary>Padding, 0.</summary>
        public uint reserved;
        /// <summary>Lower bound.</summary>
        public double min;
        /// <summary>Upper bound.</summary>
        public double max;
        /// <summary>Slider step (0 = continuous).</summary>
        public double step;
    }

    /// <summary>C <c>SgOptimizeParams</c>: Parameters of <c>sg_optimize</c>; fill with <c>sg_optimize_params_default</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgOptimizeParams
    {
        /// <summary>Set to `sizeof(SgOptimizeParams)`.</summary>
        public uint struct_size;
        /// <summary>Children per generation (0 = the population size, the default). (Worker threads follow rayon's global pool, `RAYON_NUM_THREADS`; the result does not depend on their number.)</summary>
        public uint offspring;
        /// <summary>Population size (&gt;= 2). Default 100.</summary>
        public ulong population;
        /// <summary>Generations, the initial population counting as the first (at most population + (generations - 1) x offspring evaluations). Default 100.</summary>
        public ulong generations;
        /// <summary>Stop after this many evaluations (0 = no limit).</summary>
        public ulong max_evaluations;
        /// <summary>Seed of the random streams. Default 1.</summary>
        public ulong seed;
        /// <summary>Stop starting new generations after this many seconds (0 = no limit).</summary>
        public double time_limit_s;
    }

    /// <summary>C <c>SgFrontInfo</c>: Sizes and headline figures of a front, filled by <c>sg_front_info</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgFrontInfo
    {
        /// <summary>Set to `sizeof(SgFrontInfo)`.</summary>
        public uint struct_size;
        /// <summary>Padding, 0.</summary>
        public uint reserved;
        /// <summary>Designs on the front.</summary>
        public ulong n_front;
        /// <summary>Evaluations in the history (every design evaluated).</summary>
        public ulong n_history;
        /// <summary>Genes per design.</summary>
        public ulong n_genes;
        /// <summary>Objectives per design.</summary>
        public ulong n_objectives;
        /// <summary>Constraints per design.</summary>
        public ulong n_constraints;
        /// <summary>Generations run.</summary>
        public ulong n_generations;
        /// <summary>Hypervolume of the final front (NaN when not computed).</summary>
        public double hypervolume;
        /// <summary>Wall-clock seconds of the run.</summary>
        public double seconds;
    }

    /// <summary>C <c>SgGridParams</c>: Parameters of <c>sg_grid_new</c>; fill with <c>sg_grid_params_default</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct SgGridParams
    {
        /// <summary>Set to `sizeof(SgGridParams)`.</summary>
        public uint struct_size;
        /// <summary>Non-zero: use `anchor` as the base point Pt; zero: the area centroid of the flat surface.</summary>
        public int has_anchor;
        /// <summary>Member length l, model units (&gt; 0). Default 1.</summary>
        public double length;
        /// <summary>Clockwise lattice rotation, degrees (any finite value; period 60).</summary>
        public double angle_deg;
        /// <summary>Offset of the generation point from the anchor along x, model units.</summary>
        public double dx;
        /// <summary>Offset of the generation point from the anchor along y, model units.</summary>
        public double dy;
        /// <summary>Anchor Pt in the flat domain (used when `has_anchor` is non-zero).</summary>
        public fixed double anchor[2];
        /// <summary>Lattice cells along the first lattice direction (0 = automatic).</summary>
        public uint nx;
        /// <summary>Lattice cell rows (0 = automatic).</summary>
        public uint ny;
        /// <summary>Smoothing sweeps over boundary nodes.</summary>
        public uint boundary_iterations;
        /// <summary>Smoothing sweeps over interior nodes.</summary>
        public uint interior_iterations;
        /// <summary>Smoothing step, (0, 1].</summary>
        public double strength;
        /// <summary>Laplacian share of the interior relaxation step (0 = pure springs).</summary>
        public double fairing;
        /// <summary>Smoothing quality guard, degrees.</summary>
        public double min_angle_deg;
        /// <summary>Quality polish threshold, degrees (0 = no polish).</summary>
        public double polish_angle_deg;
        /// <summary>Points (`3 * n_fixed_points` doubles, model units) whose nearest nodes are held; may be NULL when `n_fixed_points` is 0.</summary>
        public IntPtr fixed_points;
        /// <summary>Number of fixed points.</summary>
        public UIntPtr n_fixed_points;
    }

    /// <summary>C <c>SgGridMetrics</c>: Headline metrics of a grid, filled by <c>sg_grid_metrics</c> (lengths in model units).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgGridMetrics
    {
        /// <summary>Set to `sizeof(SgGridMetrics)`.</summary>
        public uint struct_size;
        /// <summary>Number of node types (distinct valences).</summary>
        public uint node_types;
        /// <summary>Nodes.</summary>
        public ulong n_nodes;
        /// <summary>Interior nodes.</summary>
        public ulong n_interior;
        /// <summary>Interior nodes with valence other than 6.</summary>
        public ulong n_irregular_interior;
        /// <summary>Members.</summary>
        public ulong n_members;
        /// <summary>Triangles.</summary>
        public ulong n_triangles;
        /// <summary>Member length types at the surface's tolerance.</summary>
        public ulong member_length_types;
        /// <summary>Total member length.</summary>
        public double member_total_length;
        /// <summary>Mean member length.</summary>
        public double member_mean;
        /// <summary>Standard deviation of member lengths.</summary>
        public double member_std;
        /// <summary>Coefficient of variation r = std / mean.</summary>
        public double member_cov;
        /// <summary>Shortest member.</summary>
        public double member_min;
        /// <summary>Longest member.</summary>
        public double member_max;
        /// <summary>Mean triangle shape factor (1 = equilateral).</summary>
        public double shape_mean;
        /// <summary>Smallest shape factor.</summary>
        public double shape_min;
        /// <summary>Smallest triangle angle, degrees.</summary>
        public double min_angle_deg;
        /// <summary>Largest triangle angle, degrees.</summary>
        public double max_angle_deg;
        /// <summary>Mean grid-line kink at regular interior nodes, degrees.</summary>
        public double kink_mean_deg;
        /// <summary>Largest kink, degrees.</summary>
        public double kink_max_deg;
        /// <summary>Largest node distance to the surface.</summary>
        public double max_node_distance;
        /// <summary>Hausdorff distance between grid boundary and surface boundary.</summary>
        public double boundary_hausdorff;
        /// <summary>Grid surface area, model units squared.</summary>
        public double area;
    }

    /// <summary>C <c>SgStructureParams</c>: Parameters of the structural analysis; fill with <c>sg_structure_params_default</c>. Section dimensions mm, everything else SI, support points model units.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct SgStructureParams
    {
        /// <summary>Set to `sizeof(SgStructureParams)` (done by `sg_structure_params_default`).</summary>
        public uint struct_size;
        /// <summary>`SG_SECTION_IBEAM` (default), `SG_SECTION_RHS`, `SG_SECTION_CHS` or `SG_SECTION_GIVEN`.</summary>
        public int section_kind;
        /// <summary>Section dimensions in mm (see the kinds); default 250, 120, 6, 8.</summary>
        public fixed double section_dims[4];
        /// <summary>For `SG_SECTION_GIVEN`: A (m2), Iy (strong, m4), Iz (m4), J (m4), Wy (m3), Wz (m3).</summary>
        public fixed double section_properties[6];
        /// <summary>Young's modulus, Pa (default 70e9, aluminium 6061-T6).</summary>
        public double youngs_modulus;
        /// <summary>Poisson's ratio (default 0.3).</summary>
        public double poisson_ratio;
        /// <summary>Shear modulus, Pa (default 27e9; &lt;= 0 derives E / (2 (1 + nu))).</summary>
        public double shear_modulus;
        /// <summary>Density, kg/m3 (default 2700).</summary>
        public double density;
        /// <summary>Design strength f_0.2 / f_y, Pa (default 240e6).</summary>
        public double strength;
        /// <summary>Area load, kN/m2, global -Z (default 1.0).</summary>
        public double load_kn_m2;
        /// <summary>1: apply the area load to the plan projection (snow); 0: surface area (default).</summary>
        public int plan_load;
        /// <summary>1: add self-weight; 0: not (default).</summary>
        public int self_weight;
        /// <summary>One model unit in metres (default 1.0; 0.001 for mm).</summary>
        public double model_unit_m;
        /// <summary>1: fixed supports (all six DOFs); 0: hinged (default).</summary>
        public int support_fixed;
        /// <summary>Number of automatic supports along the outer boundary, used when `support_points` is NULL (default 6).</summary>
        public uint support_auto_count;
        /// <summary>Support points, `3 * n_support_points` doubles (model units), snapped to the nearest boundary node; NULL for automatic supports.</summary>
        public IntPtr support_points;
        /// <summary>Number of support points.</summary>
        public UIntPtr n_support_points;
        /// <summary>Largest snap distance, model units; &lt;= 0 means the mean member length (default 0).</summary>
        public double support_tolerance;
        /// <summary>Buckling modes to compute (default 0 = none).</summary>
        public uint buckling_modes;
        /// <summary>Elements per member in the buckling analysis (default 2).</summary>
        public uint buckling_subdivisions;
        /// <summary>1: keep the torsional term of Kg with I_p = Iy + Iz; 0: omit it (default).</summary>
        public int kg_torsion_polar;
        /// <summary>The load case whose axial forces the buckling analysis uses (default 0, the first).</summary>
        public uint buckling_case;
        /// <summary>More load cases (<c>SgLoadCase*</c>), <c>n_extra_load_cases</c> of them, or NULL (default).</summary>
        public IntPtr extra_load_cases;
        /// <summary>Number of extra load cases.</summary>
        public UIntPtr n_extra_load_cases;
        /// <summary>Point loads (<c>SgPointLoad*</c>), <c>n_point_loads</c> of them, or NULL (default).</summary>
        public IntPtr point_loads;
        /// <summary>Number of point loads.</summary>
        public UIntPtr n_point_loads;
    }

    /// <summary>C <c>SgLoadCase</c>: a load case after the first one of <c>SgStructureParams</c> (plain data, no struct_size).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgLoadCase
    {
        /// <summary>Area load, kN/m2, global -Z.</summary>
        public double load_kn_m2;
        /// <summary>1: on the plan projection (snow); 0: on the surface area.</summary>
        public int plan_load;
        /// <summary>1: add the members' self-weight; 0: not.</summary>
        public int self_weight;
    }

    /// <summary>C <c>SgPointLoad</c>: a load at a point, applied at the nearest node (plain data, no struct_size).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct SgPointLoad
    {
        /// <summary>Where the load acts, model units.</summary>
        public fixed double point[3];
        /// <summary>[Fx, Fy, Fz, Mx, My, Mz], N and N m, global axes.</summary>
        public fixed double load[6];
        /// <summary>Its load case: 0 the first, k the extra_load_cases[k - 1].</summary>
        public uint load_case;

        /// <summary>A point load at <paramref name="point"/> (3 values, model units) with <paramref name="load"/>
        /// (3 forces in N, or 6 components with the moments in N m) in load case <paramref name="loadCase"/>.</summary>
        public static SgPointLoad Create(double[] point, double[] load, uint loadCase = 0)
        {
            if (point == null || point.Length != 3)
            {
                throw new ArgumentException("a point load's point takes 3 coordinates", "point");
            }
            if (load == null || (load.Length != 3 && load.Length != 6))
            {
                throw new ArgumentException("a point load takes 3 forces or 6 components", "load");
            }
            var p = new SgPointLoad { load_case = loadCase };
            for (int i = 0; i < 3; i++)
            {
                p.point[i] = point[i];
            }
            for (int i = 0; i < load.Length; i++)
            {
                p.load[i] = load[i];
            }
            return p;
        }
    }

    /// <summary>C <c>SgFrameResult</c>: Summary of a space-frame analysis, filled by <c>sg_grid_analyze</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgFrameResult
    {
        /// <summary>Set to `sizeof(SgFrameResult)` (done by `sg_frame_result_default`).</summary>
        public uint struct_size;
        /// <summary>One of `SG_BUCKLING_*`.</summary>
        public int buckling_status;
        /// <summary>Strain energy U = 1/2 F.u, J.</summary>
        public double strain_energy_j;
        /// <summary>Sum of element energies, J (cross-check of U).</summary>
        public double element_energy_j;
        /// <summary>Equilibrium residual |K u - F| / |F|.</summary>
        public double equilibrium_residual;
        /// <summary>Largest node translation, m.</summary>
        public double max_displacement_m;
        /// <summary>Total member mass, kg.</summary>
        public double mass_kg;
        /// <summary>Largest combined stress |N|/A + |My|/Wy + |Mz|/Wz, Pa.</summary>
        public double max_stress_pa;
        /// <summary>Largest utilisation (stress / strength).</summary>
        public double max_utilisation;
        /// <summary>Lowest positive buckling factor (NaN when none was computed or found).</summary>
        public double first_buckling_factor;
        /// <summary>Node count.</summary>
        public ulong n_nodes;
        /// <summary>Member count.</summary>
        public ulong n_members;
        /// <summary>Free DOFs.</summary>
        public ulong n_free_dofs;
        /// <summary>Number of buckling factors found.</summary>
        public ulong n_buckling_factors;
        /// <summary>Node of the largest displacement.</summary>
        public uint max_displacement_node;
        /// <summary>Member of the largest utilisation.</summary>
        public uint max_utilisation_member;
    }
}

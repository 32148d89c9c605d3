using System;
using System.Collections.Generic;
using Grasshopper.Kernel;
using ShellGrid;

namespace ShellGridGh
{
    /// <summary>Evaluates one design of a problem: its objectives and constraints, and the grid as a mesh and lines.</summary>
    public sealed class EvaluateDesignComponent : ShellGridComponent
    {
        private readonly ProblemCache cache = new ProblemCache();

        /// <summary>Registers the component.</summary>
        public EvaluateDesignComponent()
            : base("Evaluate Design", "Eval",
                "Builds and scores one design of a shellgrid problem from its gene values (in Gene Info order)", "Design")
        {
        }

        /// <summary>Stable identity of this component in saved definitions.</summary>
        public override Guid ComponentGuid
        {
            get { return new Guid("9a4c2f70-1e6b-4d38-8b5a-2c7e0f9d3b24"); }
        }

        /// <summary>Problem, Genes, Folder, Unit.</summary>
        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddTextParameter("Problem", "P", "Problem configuration as JSON text (e.g. examples/case_study.json)", GH_ParamAccess.item);
            p.AddNumberParameter("Genes", "X", "One value per gene, in Gene Info order, within its bounds", GH_ParamAccess.list);
            p.AddTextParameter("Folder", "F", "Folder that relative surface files are resolved against (empty = current folder)",
                GH_ParamAccess.item, "");
            p.AddNumberParameter("Unit", "u",
                "One model unit of the problem's surface in metres (0.001 for the millimetre case study) to scale the geometry "
                + "to the document's units; 0 keeps the problem's own units", GH_ParamAccess.item, 0.0);
        }

        /// <summary>Objectives, Objective names, Constraints, Feasible, Mesh, Lines, Nodes, Report.</summary>
        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddNumberParameter("Objectives", "O", "Objective values (minimised), in Gene Info's Objectives order", GH_ParamAccess.list);
            p.AddTextParameter("Names", "N", "Objective names", GH_ParamAccess.list);
            p.AddNumberParameter("Constraints", "G", "Constraint values (g <= 0 feasible)", GH_ParamAccess.list);
            p.AddBooleanParameter("Feasible", "OK", "True when every constraint is <= 0", GH_ParamAccess.item);
            p.AddMeshParameter("Mesh", "M", "The grid's triangles", GH_ParamAccess.item);
            p.AddLineParameter("Members", "L", "The grid's members", GH_ParamAccess.list);
            p.AddPointParameter("Nodes", "Pt", "The grid's nodes", GH_ParamAccess.list);
            p.AddTextParameter("Report", "R", "The grid's full report (lattice, smoothing, metrics) as JSON", GH_ParamAccess.item);
        }

        /// <summary>Evaluates the genes and decodes the grid; a design that cannot be built shows as the component's error.</summary>
        protected override void Solve(IGH_DataAccess da)
        {
            string json = null, folder = "";
            var genes = new List<double>();
            double unit = 0.0;
            if (!da.GetData(0, ref json) || !da.GetDataList(1, genes))
            {
                return;
            }
            da.GetData(2, ref folder);
            da.GetData(3, ref unit);
            Problem problem = cache.Get(json, folder);
            double[] x = genes.ToArray();
            Evaluation e = problem.Evaluate(x);
            da.SetDataList(0, e.Objectives);
            da.SetDataList(1, problem.Objectives);
            da.SetDataList(2, e.Constraints);
            da.SetData(3, Array.TrueForAll(e.Constraints, g => g <= 0));
            using (Grid grid = problem.Decode(x))
            {
                double factor = unit > 0 ? RhinoConvert.ModelUnitToDocument(unit) : 1.0;
                double[] nodes = RhinoConvert.Scale(grid.Nodes, factor);
                da.SetData(4, RhinoConvert.ToRhinoMesh(nodes, grid.Triangles));
                da.SetDataList(5, RhinoConvert.ToLines(nodes, grid.Members));
                da.SetDataList(6, RhinoConvert.ToPoints(nodes));
                da.SetData(7, grid.ReportJson);
            }
        }

        /// <summary>Frees the cached problem with the component.</summary>
        public override void RemovedFromDocument(GH_Document document)
        {
            cache.Dispose();
            base.RemovedFromDocument(document);
        }
    }
}

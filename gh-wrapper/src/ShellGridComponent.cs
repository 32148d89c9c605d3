using System;
using System.Drawing;
using Grasshopper.Kernel;
using ShellGrid;

namespace ShellGridGh
{
    /// <summary>
    /// Base of every ShellGrid component: category "ShellGrid", and shellgrid errors become the component's
    /// red runtime message (status name and the library's message) instead of an exception dialog.
    /// </summary>
    public abstract class ShellGridComponent : GH_Component
    {
        /// <summary>A component in the "ShellGrid" tab, panel <paramref name="subcategory"/>.</summary>
        protected ShellGridComponent(string name, string nickname, string description, string subcategory)
            : base(name, nickname, description, "ShellGrid", subcategory)
        {
        }

        /// <summary>Runs <see cref="Solve"/> and reports shellgrid failures on the component.</summary>
        protected sealed override void SolveInstance(IGH_DataAccess da)
        {
            try
            {
                Solve(da);
            }
            catch (ShellGridException e)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, e.StatusName + ": " + e.NativeMessage);
            }
            catch (ShellGridLoadException e)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, e.Message);
            }
        }

        /// <summary>The component's work: read inputs, call ShellGrid.Native through <see cref="RhinoConvert"/>, set outputs.</summary>
        protected abstract void Solve(IGH_DataAccess da);

        /// <summary>No icon yet (Grasshopper shows the nickname).</summary>
        protected override Bitmap Icon
        {
            get { return null; }
        }
    }
}

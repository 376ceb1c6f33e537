# Every VTK module used anywhere in the tree must be named here, or linking fails.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonColor CommonTransforms
  IOXML IOLegacy IOImage IOExport IOOggTheora
  FiltersCore FiltersGeneral FiltersGeometry FiltersSources FiltersModeling FiltersExtraction
  ImagingCore
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType RenderingContext2D
  RenderingContextOpenGL2 InteractionStyle ChartsCore ViewsContext2D)

/**
 * The IBL engine, loaded on demand: nothing of src/gl/ibl's pipeline (its shaders, the
 * environments, three.js's PMREM) is fetched or compiled until a <pbr-ibl> is on the page. One
 * promise per page, shared by every widget; the widget bundle keeps these as chunks of their own.
 */
type EngineModule = typeof import('../../gl/ibl/engine');
type DisplayModule = typeof import('../../gl/ibl/display');
type ProgramsModule = typeof import('../../gl/ibl/programs');
type PipelineModule = typeof import('../../gl/ibl/pipeline');
type SceneModule = typeof import('../../gl/ibl/scene');

export interface IblModules {
  engine: EngineModule;
  display: DisplayModule;
  programs: ProgramsModule;
  pipeline: PipelineModule;
  scene: SceneModule;
}

let modules: Promise<IblModules> | null = null;

/** Import the engine's modules (once per page). */
export function loadModules(): Promise<IblModules> {
  modules ??= Promise.all([
    import('../../gl/ibl/engine'),
    import('../../gl/ibl/display'),
    import('../../gl/ibl/programs'),
    import('../../gl/ibl/pipeline'),
    import('../../gl/ibl/scene'),
  ]).then(([engine, display, programs, pipeline, scene]) => ({ engine, display, programs, pipeline, scene }));
  return modules;
}

/**
 * PBR Lab's reference BRDF: float64, pure, no DOM. The source of truth that the GLSL twins,
 * plots and lessons are tested against.
 */
export type { Vec3 } from './vec3';
export type { Material, Model, ResolvedModel, GeometryModel, FresnelModel, DiffuseModel } from './models';
export { DEFAULT_MODEL, GEOMETRY_MODELS, FRESNEL_MODELS, DIFFUSE_MODELS, resolveModel, allModels } from './models';
export type { BrdfValue, BrdfTerms, TermSteps } from './evaluateBrdf';
export { evaluateBrdf, evaluateTerms, evaluateTermsWith, REFERENCE_STEPS, specularF0 } from './evaluateBrdf';
export type { LessonSwitches } from './lesson';
export { evaluateLessonTerms, lessonSteps, REFERENCE_SWITCHES, roughnessFloor } from './lesson';
export { splitSum, directionalAlbedo, averageAlbedo } from './albedo';
export * from './constants';

export { alphaFromRoughness } from './roughness';
export { D_GGX } from './D_GGX';
export { Lambda_GGX } from './Lambda_GGX';
export { G1_Smith } from './G1_Smith';
export { G1_SchlickGGX, k_SchlickGGX, G_SchlickGGX, V_SchlickGGX } from './G_SchlickGGX';
export { G_SmithSeparable, V_SmithSeparable } from './G_SmithSeparable';
export { G_SmithHeightCorrelated, V_SmithGGXCorrelated } from './V_SmithGGXCorrelated';
export { F_Schlick, F_avg_Schlick } from './F_Schlick';
export { F_Dielectric, etaFromF0 } from './F_Dielectric';
export { Fd_Lambert } from './Fd_Lambert';
export { Fd_Burley } from './Fd_Burley';
export { BlinnPhong, shininessFromRoughness, blinnPhongSpecularColor, evaluateBlinnPhong } from './BlinnPhong';
export { f_ms_KullaConty, F_ms_KullaConty } from './multiScatter';
export { G_BY_MODEL, V_BY_MODEL } from './geometry';

export type { SplitSum, SamplingStrategy, SplitSumTableOptions } from './integrate/splitSum';
export { splitSumQuadrature, splitSumMonteCarlo, splitSumClipped, splitSumTable } from './integrate/splitSum';
export { tableNdotV, tableRoughness, nodeAxis, dfgLookup } from './integrate/lutCoords';
export { dominantDirectionMix } from './integrate/dominantDirection';
export { goldenSectionMax } from './integrate/goldenSection';
export type { EnergyTable } from './integrate/energy';
export { energyTable, lookupEnergy, lookupEnergyLost, energyU, energyMu, energyRowRoughness, energyY } from './integrate/energy';
export * from './integrate/samplers';
export { hammersley, radicalInverseBase2 } from './integrate/hammersley';
export { sobol2Bits, pcgHash, mulberry32 } from './integrate/random';
export { orthonormalBasis } from './integrate/basis';
export { gaussLegendre, integrate1D } from './integrate/gaussLegendre';
export { directionalReflectance } from './integrate/reflectance';

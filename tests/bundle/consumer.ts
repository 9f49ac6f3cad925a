/**
 * An author's TypeScript against the built widget bundle (dist/widgets, mapped to 'pbr-lab' by
 * tests/bundle/tsconfig.json): every element class and readout type is importable and typed.
 * Type-checked by `npm run test:bundle`, never run.
 */
import type {
  PbrEnergy,
  PbrFurnace,
  PbrIbl,
  PbrLobe,
  PbrMaterial,
  EnergyReadout,
  FurnaceReadout,
  IblReadout,
  LobeElementReadout,
  MaterialReadout,
  PickDetail,
} from 'pbr-lab';

const sphere: PbrMaterial = document.createElement('pbr-material');
sphere.roughness = 0.3;
const material: MaterialReadout = sphere.readout;
const alpha: number = material.alpha;
sphere.addEventListener('pbr-pick', (e) => {
  const pick = (e as CustomEvent<PickDetail>).detail;
  console.log(pick.terms?.D);
});

const lobe: PbrLobe = document.createElement('pbr-lobe');
const lobeReadout: LobeElementReadout = lobe.readout;
const energy: PbrEnergy = document.createElement('pbr-energy');
const energyReadout: EnergyReadout = energy.readout;
const furnace: PbrFurnace = document.createElement('pbr-furnace');
const furnaceReadout: FurnaceReadout = furnace.readout;
const ibl: PbrIbl = document.createElement('pbr-ibl');
const iblReadout: IblReadout = ibl.readout;

// @ts-expect-error roughness is a number, not a string
sphere.roughness = 'rough';

export const used = [alpha, lobeReadout, energyReadout, furnaceReadout, iblReadout];

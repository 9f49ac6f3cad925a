/** The URL of the shipped DFG LUT of schlick-ggx (../dfgLut.ts): a file of the site's build, a data URL in the widget bundle; a module of its own so a page fetches only the models it uses. */
export default new URL('../dfg-lut-schlick-ggx.bin', import.meta.url).href;

/** The URL of the shipped DFG LUT of smith-separable (../dfgLut.ts): a file of the site's build, a data URL in the widget bundle; a module of its own so a page fetches only the models it uses. */
export default new URL('../dfg-lut-smith-separable.bin', import.meta.url).href;

/** Entry of every lesson page: page chrome and KaTeX styles, the widgets, equation links. */
import 'katex/dist/katex.min.css';
import './page.css';
import '../widgets/index';
import { installTermLinks } from './terms';

installTermLinks();

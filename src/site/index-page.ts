/** Entry of the index page: page chrome and the widgets (the live sphere at the top). */
import './projector';
import './page.css';
import './print.css';
import './offline';
import '../widgets/index';
import { installPageLinks } from './page-links';

installPageLinks(new URL('.', location.href));

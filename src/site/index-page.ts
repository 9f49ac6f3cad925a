/** Entry of the index page: page chrome and the widgets it has (the live sphere at the top), loaded on demand. */
import './projector';
import './page.css';
import './print.css';
import './offline';
import { defineWidgetsOnDemand } from '../widgets/on-demand';
import { installPageLinks } from './page-links';

void defineWidgetsOnDemand().then(() => installPageLinks(new URL('.', location.href)));

import './ui/styles.css';
import { startApp } from './ui/app';
import { startOfflineSupport } from './ui/offline';

const root = document.getElementById('app')!;
startApp(root);
startOfflineSupport(document.body);

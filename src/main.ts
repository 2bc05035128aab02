import './ui/styles.css';
import { startApp } from './app/shell';
import { startOfflineSupport } from './app/offline';

const root = document.getElementById('app')!;
startApp(root);
startOfflineSupport(document.body);

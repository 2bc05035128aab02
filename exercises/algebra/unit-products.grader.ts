/** The same rule as the product table: the answer must be written as one signed unit. */
export { default } from './product-table.grader';
